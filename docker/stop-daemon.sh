#!/usr/bin/env bash
# Stops the Docker daemon that docker/start-daemon.sh started (by its recorded PID), and only
# that one: a daemon started any other way is left running. Bounded: TERM, up to 30 s, KILL.
set -uo pipefail
STATE="${SWARM_DOCKER_STATE:-/run/swarm-docker}"
PIDFILE="$STATE/dockerd.pid"
log() { echo "[stop-daemon] $*"; }

if [ ! -s "$PIDFILE" ]; then log "no daemon recorded in $PIDFILE: nothing to stop"; exit 0; fi
pid=$(cat "$PIDFILE")
if ! [ -d "/proc/$pid" ] || [ "$(cat "/proc/$pid/comm" 2>/dev/null)" != dockerd ]; then
    log "recorded pid $pid is not a running dockerd: nothing to stop"
else
    # its managed containerd (a child) normally exits with it; remember it to make sure
    kids=$(ps -eo pid=,ppid=,comm= | awk -v p="$pid" '$2==p && $3 ~ /^containerd/ {print $1}')
    log "stopping dockerd pid $pid (it stops its containers and its containerd${kids:+ pid $kids})"
    kill -TERM "$pid"
    for _ in $(seq 30); do [ -d "/proc/$pid" ] || break; sleep 1; done
    if [ -d "/proc/$pid" ]; then log "still running after 30 s: SIGKILL"; kill -KILL "$pid"; sleep 1; fi
    for k in $kids; do
        for _ in $(seq 10); do [ -d "/proc/$k" ] || break; sleep 1; done
        if [ -d "/proc/$k" ]; then log "its containerd pid $k is still running: SIGTERM"; kill -TERM "$k"; fi
    done
    log "stopped"
fi
rm -f "$PIDFILE"

# Put back the host state that dockerd changed and leaves behind (recorded by start-daemon.sh),
# only where it was not there before the daemon started.
if [ -s "$STATE/host-before" ]; then
    forward_policy=""; ip_forward=""; docker0=""; gwbridge=""; docker_chains=""
    # shellcheck disable=SC1091
    . "$STATE/host-before"
    if [ "$docker_chains" = no ]; then
        for t in filter nat; do
            iptables -w -t "$t" -S 2>/dev/null \
                | grep -E '^-A (INPUT|FORWARD|OUTPUT|PREROUTING|POSTROUTING) .*(DOCKER|docker0)' \
                | while read -r -a rule; do iptables -w -t "$t" -D "${rule[@]:1}" 2>/dev/null; done
            for c in $(iptables -w -t "$t" -S 2>/dev/null | awk '$1=="-N" && $2 ~ /^DOCKER/ {print $2}'); do
                iptables -w -t "$t" -F "$c" 2>/dev/null
            done
            for c in $(iptables -w -t "$t" -S 2>/dev/null | awk '$1=="-N" && $2 ~ /^DOCKER/ {print $2}'); do
                iptables -w -t "$t" -X "$c" 2>/dev/null
            done
        done
        log "removed dockerd's iptables chains"
    fi
    if [ -n "$forward_policy" ] && [ "$(iptables -w -S FORWARD 2>/dev/null | awk '$1=="-P"{print $3; exit}')" != "$forward_policy" ]; then
        iptables -w -P FORWARD "$forward_policy" && log "FORWARD policy back to $forward_policy"
    fi
    if [ -n "$ip_forward" ] && [ "$(sysctl -n net.ipv4.ip_forward)" != "$ip_forward" ]; then
        sysctl -qw net.ipv4.ip_forward="$ip_forward" && log "net.ipv4.ip_forward back to $ip_forward"
    fi
    if [ "$docker0" = no ] && ip link show docker0 >/dev/null 2>&1; then
        ip link del docker0 && log "removed docker0"
    fi
    if [ "$gwbridge" = no ] && ip link show docker_gwbridge >/dev/null 2>&1; then
        ip link del docker_gwbridge && log "removed docker_gwbridge (swarm mode's)"
    fi
    rm -f "$STATE/host-before"
fi
