#!/usr/bin/env bash
# The `swarm` command: help, JSON output, --out files, and bad input that names what is wrong
# and exits 2 without running anything.
set -u
SWARM="$1"
SRC="$2"
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
fail=0
check() {  # check NAME EXPECTED_EXIT NEEDLE -- command...
  local name="$1" want="$2" needle="$3"
  shift 4
  local out
  out=$("$@" 2>&1)
  local got=$?
  if [ "$got" -ne "$want" ]; then
    echo "FAIL $name: exit $got, wanted $want"; echo "$out" | head -5; fail=1; return
  fi
  if [ -n "$needle" ] && ! grep -qF -- "$needle" <<<"$out"; then
    echo "FAIL $name: output lacks '$needle'"; echo "$out" | head -5; fail=1; return
  fi
  echo "ok   $name"
}

check help 0 "run" -- "$SWARM" --help
check run-help 0 "--replicates" -- "$SWARM" run --help
check no-subcommand 2 "" -- "$SWARM"
check missing-file 2 "cannot open the scenario file" -- "$SWARM" run "$TMP/nope.yaml"

printf 'robots:\n  cuont: 3\n' > "$TMP/unknown.yaml"
check unknown-field 2 "robots.cuont: unknown field" -- "$SWARM" run "$TMP/unknown.yaml"
printf 'robots: {count: -4}\n' > "$TMP/negative.yaml"
check negative-count 2 "robots.count: expected a non-negative integer" -- "$SWARM" run "$TMP/negative.yaml"
printf 'parameters: {probability_of_giving_up_search: 1.2}\n' > "$TMP/prob.yaml"
check probability 2 "parameters.probability_of_giving_up_search" -- "$SWARM" run "$TMP/prob.yaml"
printf 'depots: {count: 2, placement: explicit, positions: [{x: 0, y: 0}, {x: 9, y: 0}]}\n' > "$TMP/outside.yaml"
check nest-outside 2 "depots.positions[1]" -- "$SWARM" run "$TMP/outside.yaml"
printf 'resources: {distribution: random, count: 5000}\n' > "$TMP/crowded.yaml"
check too-many 2 "resources.count" -- "$SWARM" run "$TMP/crowded.yaml"
printf 'robots: {count: 1000}\n' > "$TMP/rings.yaml"
check rings-full 2 "robots.count: 1000 robots do not fit on the start rings" -- "$SWARM" check "$TMP/rings.yaml"
printf 'robots: {count: [1, 2]}\n' > "$TMP/type.yaml"
check wrong-type 2 "robots.count: expected a single value" -- "$SWARM" run "$TMP/type.yaml"
printf 'robots: {count: 3\n' > "$TMP/broken.yaml"
check malformed 2 "malformed YAML" -- "$SWARM" run "$TMP/broken.yaml"
check bad-algorithm 2 "unknown algorithm 'antz'" -- "$SWARM" run "$SRC/scenarios/ch5-set1.yaml" --algorithm antz
check bad-flag-value 2 "" -- "$SWARM" run "$SRC/scenarios/ch5-set1.yaml" --robots many
check check-ok 0 "probability_of_switching_to_search" -- "$SWARM" check "$SRC/scenarios/ch5-set1.yaml"
printf '{[a]: 1}\n' > "$TMP/key.yaml"
check non-scalar-key 2 "a field name must be plain text" -- "$SWARM" run "$TMP/key.yaml"
check bad-fault 2 "faults[0].target: 'depot-7' does not exist" -- "$SWARM" run "$SRC/scenarios/ch5-small.yaml" --fault kill:depot-7@3
check bad-fault-flag 2 "--fault 'kill:depot-1'" -- "$SWARM" run "$SRC/scenarios/ch5-small.yaml" --fault kill:depot-1
check netem-needs-netns 2 "network faults need swarm launch --netns" -- "$SWARM" launch "$SRC/scenarios/ch5-small.yaml" --fault netem:loss=5%:all@1
check stop-needs-realtime 2 "need --mode realtime" -- "$SWARM" launch "$SRC/scenarios/ch5-small.yaml" --fault stop:depot-1@1

# Docker Swarm stacks: bad options are named; collect says what is missing.
SMALL_SCEN="$SRC/scenarios/ch5-small.yaml"
check stack-subnet 2 "--subnet: 10.0.0.0/29 has too few addresses for 11 services" -- "$SWARM" compose "$SRC/scenarios/ch5-small.yaml" --stack --subnet 10.0.0.0/29 --out "$TMP/stack"
check stack-subnet-form 2 "is not a.b.c.d/n" -- "$SWARM" compose "$SRC/scenarios/ch5-small.yaml" --stack --subnet 10.0.0.0 --out "$TMP/stack"
check hub-constraint-needs-stack 2 "--hub-constraint requires --stack" -- "$SWARM" compose "$SRC/scenarios/ch5-small.yaml" --hub-constraint "node.role == manager" --out "$TMP/stack"
check collect-no-result 1 "result.json: the world has written no result" -- "$SWARM" collect "$TMP/nothing"
# A finished run laid out as swarm compose's run/ folder: sound as it is, exit 5 with a delivery
# taken out of its history.
"$SWARM" run "$SMALL_SCEN" --duration 20 --out "$TMP/ran" --quiet >/dev/null 2>&1
mkdir -p "$TMP/proj/run" && ran=$(ls -d "$TMP"/ran/ch5-small-*/)
cp "$TMP/ran/scenario.yaml" "$TMP/proj/run/" && cp "$ran/summary.json" "$TMP/proj/run/result.json"
cp "$ran/events.log" "$TMP/proj/run/events.log"
check collect-sound 0 "lost 0  duplicated 0  dead 0  history sound" -- "$SWARM" collect "$TMP/proj"
awk '!/ delivery / || n++' "$ran/events.log" >"$TMP/proj/run/events.log"
check collect-unsound 5 "history UNSOUND" -- "$SWARM" collect "$TMP/proj"

# Flags that once wrapped, ran, or printed ranges of 300 digits (issue 26): exit 2, nothing runs.
SMALL="$SRC/scenarios/ch5-small.yaml"
check seed-negative 2 "--seed: must be a whole number from 0 to 18446744073709551615, not '-1'" -- "$SWARM" run "$SMALL" --seed -1
check seed-overflow 2 "not '99999999999999999999999'" -- "$SWARM" run "$SMALL" --seed 99999999999999999999999
check replicates-zero 2 "--replicates: must be a whole number from 1 to 4294967295, not '0'" -- "$SWARM" run "$SMALL" --replicates 0
check threads-zero 2 "--threads: must be a whole number from 1 to 4096, not '0'" -- "$SWARM" run "$SMALL" --threads 0
check duration-zero 2 "--duration: must be a number above 0" -- "$SWARM" run "$SMALL" --duration 0
check timeout-negative 2 "--timeout: must be a number above 0, not '-1'" -- "$SWARM" launch "$SMALL" --timeout -1
check netns-hosts-zero 2 "--netns-hosts: must be a whole number from 2 to 200" -- "$SWARM" launch "$SMALL" --netns-hosts 0
check domain-negative 2 "--domain: must be a whole number from 0 to 232, not '-1'" -- "$SWARM" launch "$SMALL" --domain -1
check start-rate-zero 2 "--start-rate: must be a number above 0" -- "$SWARM" launch "$SMALL" --start-rate 0
check scenario-directory 2 "is not a regular file (it is a directory)" -- "$SWARM" run "$TMP"
check scenario-device 2 "is not a regular file" -- timeout 10 "$SWARM" run /dev/zero
: > "$TMP/empty.yaml"
check scenario-empty 2 "holds no scenario" -- "$SWARM" run "$TMP/empty.yaml"
printf 'name: "../../escaped/x"\n' > "$TMP/escape.yaml"
check name-path 2 "name: must not hold '/'" -- "$SWARM" run "$TMP/escape.yaml" --out "$TMP/a/b"
if [ -e "$TMP/escaped" ]; then echo "FAIL name-path: wrote outside --out"; fail=1; fi
printf 'name: "a\xff"\n' > "$TMP/utf8.yaml"
check name-utf8 2 "name: is not valid UTF-8" -- "$SWARM" run "$TMP/utf8.yaml" --json
check faults-in-process 0 "" -- "$SWARM" run "$SRC/scenarios/ch5-small.yaml" --duration 30 --quiet --fault kill:depot-1@5 --fault kill:robot-carrying@6
check compose-bad-subnet 2 "--subnet" -- "$SWARM" compose "$SRC/scenarios/ch5-small.yaml" --out "$TMP/c0" --subnet 10.0.0.0/16

# swarm compose: a service per body and the world, each with its own address and DDS files.
if "$SWARM" compose "$SRC/scenarios/ch5-small.yaml" --out "$TMP/compose" --vendor mixed > /dev/null &&
   [ "$(grep -c 'image: swarm-emulator:latest' "$TMP/compose/docker-compose.yml")" -eq 11 ] &&
   [ "$(grep -c 'ipv4_address: 172.28.0.' "$TMP/compose/docker-compose.yml")" -eq 11 ] &&
   [ -f "$TMP/compose/run/dds/depot-1/cyclonedds.xml" ] && [ -f "$TMP/compose/run/scenario.yaml" ] &&
   grep -q 'command: \["swarm-agent", .*"--scenario", "/run/swarm/scenario.yaml"' "$TMP/compose/docker-compose.yml" &&
   grep -q 'command: \["swarm-agent", .*"--index", "7"' "$TMP/compose/docker-compose.yml" &&
   grep -q '<Peer address="172.28.0.21"/>' "$TMP/compose/run/dds/robot-0/cyclonedds.xml"; then
  echo "ok   compose"
else
  echo "FAIL compose"; fail=1
fi

# --json: one object per run, in seed order, with the documented keys.
"$SWARM" run "$SRC/scenarios/ch5-set1.yaml" --duration 20 --replicates 3 --threads 2 --json --quiet > "$TMP/runs.jsonl"
if python3 - "$TMP/runs.jsonl" <<'PY'
import json, sys
rows = [json.loads(l) for l in open(sys.argv[1])]
assert len(rows) == 3, rows
assert [r["seed"] for r in rows] == [1, 2, 3]
need = ["scenario", "algorithm", "seed", "robots", "depots", "resources_placed",
        "resources_collected", "sim_seconds", "ticks", "time_to_fraction_s", "collision_s",
        "search_s", "travel_s", "resources_lost", "resources_duplicated", "event_log_sha256",
        "wall_s", "robot_ticks_per_s"]
for r in rows:
    missing = [k for k in need if k not in r]
    assert not missing, missing
    assert r["ticks"] == 640 and r["robots"] == 24 and r["resources_lost"] == 0
PY
then echo "ok   json"; else echo "FAIL json"; fail=1; fi

# --out: per-run event log, per-minute CSV, SVG picture, summary; all-runs CSV.
"$SWARM" run "$SRC/scenarios/ch5-set1.yaml" --duration 70 --out "$TMP/out" --quiet > /dev/null
run_dir=$(ls -d "$TMP"/out/ch5-set1-mpfa_static-*-s1 2>/dev/null | head -1)
for f in events.log per_minute.csv arena.svg summary.json; do
  if [ ! -s "$run_dir/$f" ]; then echo "FAIL out: no $f"; fail=1; fi
done
if [ "$(wc -l < "$TMP/out/runs.csv")" -ne 2 ]; then echo "FAIL out: runs.csv"; fail=1; fi
if [ "$(wc -l < "$run_dir/per_minute.csv")" -ne 3 ]; then echo "FAIL out: per_minute.csv rows"; fail=1; fi
# The event log's fingerprint is the one in the summary.
sha=$(sha256sum "$run_dir/events.log" | cut -d' ' -f1)
if ! grep -q "$sha" "$run_dir/summary.json"; then echo "FAIL out: sha256 of events.log"; fail=1; else echo "ok   out"; fi
exit $fail
