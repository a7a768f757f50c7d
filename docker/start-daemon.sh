#!/usr/bin/env bash
# Starts a Docker daemon by hand (no systemd here) if none answers, and waits for it.
# Idempotent: a daemon that already answers `docker info` is left alone (and not recorded, so
# docker/stop-daemon.sh will not stop it); one this script started is recorded in
# $SWARM_DOCKER_STATE/dockerd.pid and reused on the next call.
# Tries, in order, until one answers (each bounded by $SWARM_DOCKER_WAIT seconds):
#   1. dockerd with its defaults (overlay2, docker0 bridge, iptables)   <- works on this kind
#   2. --iptables=false --bridge=none   (no iptables: no docker0, no NAT; user-defined bridge
#      networks still carry container-to-container traffic, and network_mode: host works)
#   3. --storage-driver vfs                                             (overlay unavailable)
#   4. --storage-driver vfs --iptables=false --bridge=none
# Exit codes: 0 a daemon answers; 77 none could be reached or started (reason printed).
# Env: SWARM_DOCKER_STATE (default /run/swarm-docker), SWARM_DOCKER_WAIT (default 40),
#      SWARM_DOCKER_NO_INSTALL=1 (do not apt-get install docker.io when dockerd is missing),
#      SWARM_DOCKER_MODE=default|nobridge|vfs|vfs-nobridge (start with that attempt only).
set -uo pipefail

STATE="${SWARM_DOCKER_STATE:-/run/swarm-docker}"
WAIT="${SWARM_DOCKER_WAIT:-40}"
SOCK=/var/run/docker.sock
PIDFILE="$STATE/dockerd.pid"
LOG="$STATE/dockerd.log"
log() { echo "[start-daemon] $*"; }
skip() { echo "[start-daemon] skipped: $*"; exit 77; }

answers() { timeout 10 docker -H "unix://$SOCK" info >/dev/null 2>&1; }
ours_alive() {
    [ -s "$PIDFILE" ] || return 1
    local pid; pid=$(cat "$PIDFILE")
    [ -d "/proc/$pid" ] && [ "$(cat "/proc/$pid/comm" 2>/dev/null)" = dockerd ]
}

if answers; then
    if ours_alive; then log "Docker daemon already running (started by this script, pid $(cat "$PIDFILE"))"
    else log "Docker daemon already running (not started by this script; stop-daemon.sh will leave it)"; fi
    exit 0
fi
if ours_alive; then
    pid=$(cat "$PIDFILE")
    log "our dockerd (pid $pid) is alive but does not answer yet; waiting up to ${WAIT}s"
    for _ in $(seq "$WAIT"); do answers && { log "Docker daemon answers"; exit 0; }; sleep 1; done
    skip "dockerd pid $pid does not answer 'docker info' (log: $LOG)"
fi

[ "$(id -u)" = 0 ] || skip "starting dockerd needs root"
if ! command -v dockerd >/dev/null 2>&1; then
    if [ "${SWARM_DOCKER_NO_INSTALL:-0}" = 1 ]; then skip "dockerd is not installed (apt-get install docker.io)"; fi
    log "dockerd missing: apt-get install docker.io"
    export DEBIAN_FRONTEND=noninteractive
    { timeout 600 apt-get install -y -qq docker.io >/dev/null 2>&1 \
        || { timeout 300 apt-get update -qq && timeout 600 apt-get install -y -qq docker.io >/dev/null 2>&1; }; } \
        || skip "dockerd is not installed and 'apt-get install docker.io' failed"
fi
command -v docker >/dev/null 2>&1 || skip "no docker client"
mkdir -p "$STATE"

# What dockerd changes on the host and leaves behind after it stops (FORWARD policy DROP,
# ip_forward=1, DOCKER* iptables chains, docker0): recorded so that stop-daemon.sh can put back
# what was not there before. Left as it was, FORWARD DROP with br_netfilter also blocks
# user-defined bridges of a later --iptables=false daemon and routed network-namespace tests.
if [ ! -s "$STATE/host-before" ]; then
    {
        echo "forward_policy=$(iptables -w -S FORWARD 2>/dev/null | awk '$1=="-P"{print $3; exit}')"
        echo "ip_forward=$(sysctl -n net.ipv4.ip_forward 2>/dev/null)"
        echo "docker0=$(ip link show docker0 >/dev/null 2>&1 && echo yes || echo no)"
        echo "gwbridge=$(ip link show docker_gwbridge >/dev/null 2>&1 && echo yes || echo no)"   # swarm mode's
        echo "docker_chains=$(iptables -w -S DOCKER >/dev/null 2>&1 && echo yes || echo no)"
    } >"$STATE/host-before"
fi

case "${SWARM_DOCKER_MODE:-all}" in
    default|nobridge|vfs|vfs-nobridge) modes=("$SWARM_DOCKER_MODE") ;;
    *) modes=(default nobridge vfs vfs-nobridge) ;;
esac
for mode in "${modes[@]}"; do
    args=(--host "unix://$SOCK")
    case "$mode" in
        nobridge) args+=(--iptables=false --bridge=none) ;;
        vfs) args+=(--storage-driver vfs) ;;
        vfs-nobridge) args+=(--storage-driver vfs --iptables=false --bridge=none) ;;
    esac
    # a stale socket or pid file from a killed daemon would make dockerd refuse to start
    [ -S "$SOCK" ] && rm -f "$SOCK"
    [ -f /var/run/docker.pid ] && ! [ -d "/proc/$(cat /var/run/docker.pid)" ] && rm -f /var/run/docker.pid
    log "starting: dockerd ${args[*]} (log: $LOG)"
    echo "=== $(date -u +%FT%TZ) dockerd ${args[*]}" >>"$LOG"
    setsid dockerd "${args[@]}" </dev/null >>"$LOG" 2>&1 &
    pid=$!
    echo "$pid" >"$PIDFILE"
    echo "$mode" >"$STATE/mode"
    for i in $(seq "$WAIT"); do
        if answers; then
            log "Docker daemon answers after ${i}s: pid $pid, mode $mode, $(docker info --format 'storage={{.Driver}} version={{.ServerVersion}}' 2>/dev/null)"
            case "$mode" in *nobridge) log "note: no iptables/docker0 in this mode (no NAT); user-defined bridges or network_mode: host" ;; esac
            exit 0
        fi
        [ -d "/proc/$pid" ] || break
        sleep 1
    done
    if [ -d "/proc/$pid" ]; then kill -TERM "$pid" 2>/dev/null; sleep 3; kill -KILL "$pid" 2>/dev/null; fi
    wait "$pid" 2>/dev/null
    rm -f "$PIDFILE"
    log "mode $mode failed; last lines of the log:"
    tail -5 "$LOG" | sed 's/^/    /'
done
skip "no Docker daemon could be started (tried: ${modes[*]}; log: $LOG)"
