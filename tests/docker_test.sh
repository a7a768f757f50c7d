#!/usr/bin/env bash
# End-to-end test of a swarm run under docker-compose: one container per robot, per depot and
# for the world, on one user-defined bridge network with fixed IPs, DDS discovery by unicast.
#   1. starts a Docker daemon with docker/start-daemon.sh (skipped, exit 77, if impossible),
#   2. builds swarm-emulator:latest with docker/build-image.sh if it is missing or does not
#      hold the binaries of build/bin (build-image.sh compares a hash label),
#   3. run_compose_swarm: `swarm compose` writes docker-compose.yml, `docker-compose up -d`,
#      depot-0 is killed (docker kill) mid-run, the world's result JSON (bind-mounted run
#      folder) must exist and say "resources_lost": 0; `docker-compose down -v` always. With
#      --secure in SWARM_COMPOSE_FLAGS, robot-3's container must see its own key and no other.
# Everything is bounded by `timeout`; a daemon this test started is stopped at the end.
# Exit codes: 0 passed, 1 failed, 77 skipped (no Docker daemon, or no `swarm compose` yet).
# Env: DOCKER_TEST_TIMEOUT (whole test, s, default 1800), SWARM_COMPOSE_SCENARIO
#      (default scenarios/ch5-small.yaml), SWARM_COMPOSE_FLAGS (extra flags for swarm compose,
#      default "--mode realtime --duration 60"), SWARM_KILL_AFTER (s after `up`, default 25),
#      SWARM_WORLD_TIMEOUT (s, default 400), SWARM_KEEP=1 (keep the output folder),
#      SWARM_DOCKER_KEEP_DAEMON=1 (leave a daemon this test started running),
#      SWARM_CLI (default build/bin/swarm: the program run as `SWARM_CLI compose ...`).
set -uo pipefail

if [ -z "${DOCKER_TEST_INNER:-}" ]; then   # one bound for the whole test, cleanup included
    DOCKER_TEST_INNER=1 exec timeout --kill-after=60 "${DOCKER_TEST_TIMEOUT:-1800}" bash "$0" "$@"
fi

repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$repo" || exit 1
BIN="$repo/build/bin"
SWARM_CLI="${SWARM_CLI:-$BIN/swarm}"   # the CLI that writes the compose file
PROJECT="swarmtest$$"
SKIP=77
say() { echo "[docker_test] $*"; }
skip() { say "skipped: $*"; exit $SKIP; }

started_daemon=0
compose_file=""
out=""
result=1
cleanup() {
    local rc=$?
    trap - EXIT INT TERM
    if [ -n "$compose_file" ] && [ -f "$compose_file" ]; then
        say "docker-compose down -v"
        timeout 120 docker-compose -p "$PROJECT" -f "$compose_file" down -v --remove-orphans >/dev/null 2>&1 \
            || say "warning: docker-compose down failed"
    fi
    if [ -n "$out" ] && [ -d "$out" ]; then
        if [ "$rc" = 1 ] || [ "${SWARM_KEEP:-0}" = 1 ]; then say "output kept in $out"; else rm -rf "$out"; fi
    fi
    if [ "$started_daemon" = 1 ] && [ "${SWARM_DOCKER_KEEP_DAEMON:-0}" != 1 ]; then
        timeout 60 "$repo/docker/stop-daemon.sh" || true
    fi
    exit "$rc"
}
trap cleanup EXIT
trap 'say "interrupted"; exit 1' INT TERM

# --- 1. tools and the daemon --------------------------------------------------------------
[ -x "$SWARM_CLI" ] || { say "FAIL: $SWARM_CLI is missing (build the project first)"; echo "0 passed, 1 failed"; exit 1; }
# checked first, so that the skip costs no daemon start and no image build
if ! timeout 20 "$SWARM_CLI" --help 2>/dev/null | grep -qE '^\s+compose\b'; then
    say "swarm compose not available"; exit $SKIP
fi
if ! command -v docker-compose >/dev/null 2>&1; then
    say "docker-compose missing: apt-get install docker-compose"
    DEBIAN_FRONTEND=noninteractive timeout 600 apt-get install -y -qq docker-compose >/dev/null 2>&1 \
        || skip "docker-compose is not installed and could not be installed"
fi
if timeout 15 docker info >/dev/null 2>&1; then
    say "a Docker daemon already answers; using it"
else
    timeout 300 "$repo/docker/start-daemon.sh"
    rc=$?
    if [ "$rc" != 0 ]; then skip "no Docker daemon could be reached or started (start-daemon.sh exit $rc)"; fi
    started_daemon=1
fi
# A run of this test killed before its cleanup leaves its network, whose subnet the next run's
# would overlap ("Pool overlaps"): remove this test's own networks (swarmtest*) that no
# container uses.
for n in $(timeout 20 docker network ls --filter name=swarmtest --format '{{.Name}}' 2>/dev/null); do
    say "removing a stale network of an earlier run: $n"
    timeout 20 docker network rm "$n" >/dev/null 2>&1 || say "warning: $n is still in use"
done

# --- 2. the image -------------------------------------------------------------------------
# build-image.sh returns at once when the image holds these very binaries (a hash label), and
# otherwise rebuilds only what changed (first build: debootstrap + apt, about 2 minutes).
timeout 1500 "$repo/docker/build-image.sh" --no-start-daemon
rc=$?
[ "$rc" = $SKIP ] && skip "the image could not be built (build-image.sh skipped)"
[ "$rc" = 0 ] || { say "FAIL: docker/build-image.sh exit $rc"; echo "0 passed, 1 failed"; exit 1; }

# --- 3. the run ---------------------------------------------------------------------------
# run_compose_swarm: the part that depends on `swarm compose` (to be finished with it).
# Contract assumed here, adjust with the command:
#   swarm compose SCENARIO --out DIR [flags]  writes DIR/docker-compose.yml whose services are
#   world, robot-0.., depot-0.. and whose world writes its result JSON into a bind-mounted
#   folder under DIR (DIR/run/result.json, else any DIR/**/result*.json).
run_compose_swarm() {
    local scenario="${SWARM_COMPOSE_SCENARIO:-scenarios/ch5-small.yaml}"
    local flags="${SWARM_COMPOSE_FLAGS:---mode realtime --duration 60}"
    local kill_after="${SWARM_KILL_AFTER:-25}" world_timeout="${SWARM_WORLD_TIMEOUT:-400}"
    out=$(mktemp -d /tmp/swarm-compose-test.XXXXXX)

    say "swarm compose $scenario --out $out $flags"
    # shellcheck disable=SC2086
    if ! timeout 120 "$SWARM_CLI" compose "$scenario" --out "$out" $flags >"$out/compose-gen.log" 2>&1; then
        if grep -qiE 'not expected|unknown|invalid subcommand|compose' "$out/compose-gen.log" \
                && ! timeout 20 "$SWARM_CLI" compose --help >/dev/null 2>&1; then
            say "swarm compose not available"; exit $SKIP
        fi
        cat "$out/compose-gen.log"; say "FAIL: swarm compose failed"; return 1
    fi
    compose_file="$out/docker-compose.yml"
    [ -f "$compose_file" ] || { say "FAIL: no $compose_file"; return 1; }
    local dc=(docker-compose -p "$PROJECT" -f "$compose_file")
    timeout 60 "${dc[@]}" config -q || { say "FAIL: docker-compose rejects $compose_file"; return 1; }
    local services; services=$("${dc[@]}" config --services | tr '\n' ' ')
    say "services: $services"
    for s in world robot-0 depot-0; do
        [[ " $services " == *" $s "* ]] || { say "FAIL: no service $s"; return 1; }
    done

    local t0; t0=$(date +%s)
    timeout 300 "${dc[@]}" up -d >"$out/up.log" 2>&1 || { cat "$out/up.log"; say "FAIL: docker-compose up"; return 1; }
    local world depot; world=$("${dc[@]}" ps -q world); depot=$("${dc[@]}" ps -q depot-0)
    say "up in $(( $(date +%s) - t0 )) s; killing depot-0 in ${kill_after} s"
    if [[ " $flags " == *" --secure "* ]]; then   # each container sees its own key, no other
        local keys; keys=$(timeout 30 docker exec "$("${dc[@]}" ps -q robot-3)" find /run -name key.pem 2>&1 | tr '\n' ' ')
        say "robot-3's container holds: $keys"
        [ "$keys" = "/run/security/key.pem " ] || { say "FAIL: robot-3's container sees other keys than its own"; return 1; }
    fi
    sleep "$kill_after"
    if [ "$(docker inspect -f '{{.State.Running}}' "$world" 2>/dev/null)" != true ]; then
        "${dc[@]}" logs --no-color --tail 20 world
        say "FAIL: the world was no longer running when depot-0 was to be killed (raise --duration or lower SWARM_KILL_AFTER)"
        return 1
    fi
    docker kill "$depot" >/dev/null && say "killed depot-0 at $(( $(date +%s) - t0 )) s"

    local code
    code=$(timeout "$world_timeout" docker wait "$world") || { say "FAIL: the world did not exit within ${world_timeout} s"; "${dc[@]}" ps; return 1; }
    say "world exited with $code after $(( $(date +%s) - t0 )) s"
    "${dc[@]}" logs --no-color world >"$out/world.log" 2>&1
    "${dc[@]}" ps >"$out/ps.txt" 2>&1

    local res="$out/run/result.json"
    [ -f "$res" ] || res=$(find "$out" -name 'result*.json' -type f 2>/dev/null | head -1)
    if [ -z "$res" ] || [ ! -s "$res" ]; then
        tail -20 "$out/world.log"; say "FAIL: no result JSON under $out"; return 1
    fi
    say "result: $res"
    tr -d '\n' <"$res" | grep -oE '"(resources_(lost|duplicated|collected)|dead)": *(\[[^]]*\]|[0-9]+)' | tr -s ' ' | paste -sd ' '
    if ! grep -qE '"resources_lost": *0\b' "$res"; then say "FAIL: resources_lost is not 0"; return 1; fi
    [ "$code" = 0 ] || say "note: the world exited with $code"
    return 0
}

if run_compose_swarm; then
    result=0; say "PASS"; echo "1 passed, 0 failed"
else
    result=1; say "FAIL"; echo "0 passed, 1 failed"
fi
exit $result
