#!/usr/bin/env bash
# End-to-end test of a swarm run as a Docker Swarm stack: one service per robot, per depot and
# for the world, on an overlay network, DDS discovery by host name (--dds-network).
#   1. starts a Docker daemon with docker/start-daemon.sh (skipped, exit 77, if impossible) and
#      builds swarm-emulator:latest (docker/build-image.sh; at once if the image is current),
#   2. makes this daemon a one-node swarm (`docker swarm init` on 127.0.0.1) unless it is one,
#   3. lock-step, mixed vendors: `swarm compose --stack`, `docker stack deploy`, the world's
#      event log must equal `swarm run`'s on the same scenario, bit for bit;
#      the same with --secure: robot-3's task must hold its own key and no other (secrets);
#   4. real time: depot-0's task is killed (docker kill) mid-run; `swarm collect` must find the
#      history sound (0 resources lost or duplicated) and depot-0's death in it,
#   5. removes its stacks and leaves the swarm it made; stops a daemon it started.
# Exit codes: 0 passed, 1 failed, 77 skipped (no Docker daemon, or no swarm mode here).
# Env: DOCKER_TEST_TIMEOUT (whole test, s, default 1200), SWARM_KEEP=1 (keep the output folders),
#      SWARM_DOCKER_KEEP_DAEMON=1 (leave a daemon this test started running).
set -uo pipefail

if [ -z "${DOCKER_TEST_INNER:-}" ]; then   # one bound for the whole test, cleanup included
    DOCKER_TEST_INNER=1 exec timeout --kill-after=60 "${DOCKER_TEST_TIMEOUT:-1200}" bash "$0" "$@"
fi

repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$repo" || exit 1
SWARM="$repo/build/bin/swarm"
SCEN="$repo/scenarios/ch5-small.yaml"
SKIP=77
say() { echo "[docker_swarm_test] $*"; }
skip() { say "skipped: $*"; exit $SKIP; }

started_daemon=0
made_swarm=0
stacks=()
outs=()
cleanup() {
    local rc=$?
    trap - EXIT INT TERM
    for st in "${stacks[@]}"; do
        timeout 60 docker stack rm "$st" >/dev/null 2>&1 \
            || say "warning: docker stack rm $st failed"
    done
    # A stack's network goes only after its tasks have stopped: wait, or the leave keeps it.
    for st in "${stacks[@]}"; do
        for _ in $(seq 60); do
            timeout 10 docker network ls -q --filter "name=${st}_" 2>/dev/null | grep -q . || break
            sleep 1
        done
    done
    if [ "$made_swarm" = 1 ]; then
        timeout 60 docker swarm leave --force >/dev/null 2>&1 \
            || say "warning: docker swarm leave failed"
        for _ in $(seq 20); do   # made by swarm init; busy until the leave has finished
            timeout 20 docker network rm docker_gwbridge >/dev/null 2>&1 && break
            sleep 1
        done
    fi
    for o in "${outs[@]}"; do
        if [ "$rc" = 1 ] || [ "${SWARM_KEEP:-0}" = 1 ]; then say "output kept in $o"
        else rm -rf "$o"; fi
    done
    if [ "$started_daemon" = 1 ] && [ "${SWARM_DOCKER_KEEP_DAEMON:-0}" != 1 ]; then
        timeout 60 "$repo/docker/stop-daemon.sh" || true
    fi
    exit "$rc"
}
trap cleanup EXIT
trap 'say "interrupted"; exit 1' INT TERM
fail() { say "FAIL: $*"; echo "0 passed, 1 failed"; exit 1; }

# --- 1. the daemon and the image ----------------------------------------------------------
[ -x "$SWARM" ] || fail "$SWARM is missing (build the project first)"
if timeout 15 docker info >/dev/null 2>&1; then
    say "a Docker daemon already answers; using it"
else
    timeout 300 "$repo/docker/start-daemon.sh"
    rc=$?
    [ "$rc" = 0 ] || skip "no Docker daemon could be reached or started (start-daemon.sh exit $rc)"
    started_daemon=1
fi
timeout 1500 "$repo/docker/build-image.sh" --no-start-daemon
rc=$?
[ "$rc" = $SKIP ] && skip "the image could not be built (build-image.sh skipped)"
[ "$rc" = 0 ] || fail "docker/build-image.sh exit $rc"

# --- 2. a one-node swarm ------------------------------------------------------------------
state=$(timeout 15 docker info --format '{{.Swarm.LocalNodeState}}' 2>/dev/null)
if [ "$state" = inactive ]; then
    timeout 60 docker swarm init --advertise-addr 127.0.0.1 --listen-addr 127.0.0.1:2377 \
        >/dev/null 2>&1 \
        || skip "docker swarm init failed on 127.0.0.1 (swarm mode unavailable here)"
    made_swarm=1
    say "one-node swarm made (127.0.0.1)"
elif [ "$state" != active ]; then
    skip "this daemon's swarm state is '$state'"
fi

# deploy NAME OUT FLAGS...: writes the stack, deploys it; prints the world's container id.
deploy() {
    local st=$1 out=$2; shift 2
    timeout 60 "$SWARM" compose "$SCEN" --stack --out "$out" "$@" >"$out/compose.log" 2>&1 \
        || { cat "$out/compose.log" >&2; return 1; }
    stacks+=("$st")
    timeout 120 docker stack deploy -c "$out/stack.yml" "$st" >"$out/deploy.log" 2>&1 \
        || { cat "$out/deploy.log" >&2; return 1; }
}
# task_container STACK SERVICE: the container of the service's task, once it runs (60 s).
task_container() {
    local c
    for _ in $(seq 120); do
        c=$(docker ps -q -f "label=com.docker.swarm.service.name=$1_$2")
        [ -n "$c" ] && { echo "$c"; return 0; }
        sleep 0.5
    done
    docker service ps --no-trunc --format '{{.Name}} {{.CurrentState}} {{.Error}}' "$1_$2" >&2
    return 1
}
# wait_world STACK OUT: the world's task ended and wrote its result.
wait_world() {
    local w; w=$(task_container "$1" world) || { say "the world's task never ran"; return 1; }
    timeout 300 docker wait "$w" >/dev/null || { say "the world did not end in 300 s"; return 1; }
    docker service logs --no-task-ids "$1_world" >"$2/world.log" 2>&1
    [ -s "$2/run/result.json" ] || { tail -20 "$2/world.log"; say "no result.json"; return 1; }
}
# sha_of FILE: a result's event_log_sha256; engine_sha SCENARIO: swarm run's, in process.
sha_of() {
    python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["event_log_sha256"])' "$1"
}
engine_sha() {
    timeout 120 "$SWARM" run "$1" --json --quiet >"$1.run.json" && sha_of "$1.run.json"
}

# --- 3. lock-step, mixed: the engine's log -------------------------------------------------
o1=$(mktemp -d /tmp/swarm-stack-test.XXXXXX); outs+=("$o1")
st1="swarmstack$$a"
deploy "$st1" "$o1" --mode lockstep --vendor mixed --duration 20 \
    || fail "deploying the lock-step stack"
wait_world "$st1" "$o1" || fail "the lock-step stack's world"
want=$(engine_sha "$o1/run/scenario.yaml")
got=$(sha_of "$o1/run/result.json")
say "lock-step mixed stack: $(grep -o 'discovery: .*' "$o1/world.log" | head -1)"
[ -n "$want" ] && [ "$got" = "$want" ] || fail "lock-step stack log $got, in process $want"
say "ok: the lock-step stack's event log equals swarm run's ($got)"
timeout 60 "$SWARM" collect "$o1" || fail "swarm collect on the lock-step stack"

# --- 3b. the same secure: the PKI as Docker secrets, each task holding its own key only -------
o3=$(mktemp -d /tmp/swarm-stack-test.XXXXXX); outs+=("$o3")
st3="swarmstack$$c"
deploy "$st3" "$o3" --mode lockstep --vendor mixed --duration 20 --secure --subnet 10.215.0.0/16 \
    || fail "deploying the secure stack"
r3=$(task_container "$st3" robot-3) || fail "robot-3's secure task never ran"
keys=$({ timeout 30 docker exec "$r3" find / -xdev -name key.pem
         timeout 30 docker exec "$r3" find /run -name key.pem; } 2>/dev/null \
       | sort -u | tr '\n' ' ')
say "robot-3's task holds: $keys"
[ "$keys" = "/run/secrets/key.pem " ] || fail "robot-3's task sees other keys than its own"
wait_world "$st3" "$o3" || fail "the secure stack's world"
want=$(engine_sha "$o3/run/scenario.yaml")
got=$(sha_of "$o3/run/result.json")
[ -n "$want" ] && [ "$got" = "$want" ] || fail "secure lock-step stack log $got, in process $want"
say "ok: the secure lock-step stack's event log equals swarm run's"

# --- 4. real time, depot-0 killed mid-run --------------------------------------------------
o2=$(mktemp -d /tmp/swarm-stack-test.XXXXXX); outs+=("$o2")
st2="swarmstack$$b"
# Its own overlay subnet: the first stack's may still be in place, and docker refuses overlaps.
deploy "$st2" "$o2" --mode realtime --duration 30 --subnet 10.214.0.0/16 \
    || fail "deploying the real-time stack"
task_container "$st2" world >/dev/null || fail "the real-time world never ran"
for _ in $(seq 120); do grep -q . "$o2/run/events.log" 2>/dev/null && break; sleep 0.5; done
sleep 10
depot=$(task_container "$st2" depot-0) || fail "depot-0's task is not running"
docker kill "$depot" >/dev/null || fail "docker kill depot-0"
say "killed depot-0's task"
wait_world "$st2" "$o2" || fail "the real-time stack's world"
timeout 60 "$SWARM" collect "$o2" | tee "$o2/collect.txt"
[ "${PIPESTATUS[0]}" = 0 ] || fail "swarm collect: the history is not sound"
python3 - "$o2/run/summary.json" <<'EOF' || fail "the real-time stack's summary"
import json, sys
j = json.load(open(sys.argv[1]))
c = j["checker"]
assert c["ok"] and c["lost"] == 0 and c["duplicated"] == 0, c
assert c["deaths"] >= 1 and any(d.startswith("depot-0") for d in j["dead"]), j["dead"]
assert j["resources_collected"] > 0, "nothing collected"
print("[docker_swarm_test] ok: depot-0 dead, %d collected, 0 lost, 0 duplicated"
      % j["resources_collected"])
EOF
say "PASS"
echo "1 passed, 0 failed"
