#!/usr/bin/env bash
# swarm launch: every robot, depot and the world as processes over DDS. Lock-step with
# --vendor fast, cyclone and mixed must give the in-process event_log_sha256; a crashed child
# and Ctrl-C must tear everything down (no process left, no /dev/shm file).
set -u
SWARM="$1"; SRC="$2"; BASE_DOMAIN="${3:-40}"
SCEN="$SRC/scenarios/ch5-small.yaml"
fail=0
left_over() {  # processes of domain $1 still alive
  pgrep -f "swarm-(world|agent|depot) .*--domain $1 " || true
}
wait_for_depot() {  # until a depot process of domain $1 runs, for at most $2 tenths of a second
  for _ in $(seq 1 "$2"); do
    [ -n "$(pgrep -f "swarm-depot .*--domain $1 ")" ] && return 0
    sleep 0.1
  done
  return 1
}
expected=$("$SWARM" run "$SCEN" --json --quiet | python3 -c 'import json,sys; print(json.load(sys.stdin)["event_log_sha256"])')
echo "in-process: $expected"
d=$BASE_DOMAIN
for v in fast cyclone mixed; do
  d=$((d + 1))
  out=$(timeout 300 "$SWARM" launch "$SCEN" --vendor "$v" --mode lockstep --domain $d --json --timeout 240)
  rc=$?
  got=$(python3 -c 'import json,sys; d=json.loads(sys.argv[1]); print(d["event_log_sha256"], d["processes"], d["orphans"], len(d["shm_leftovers"]), d["discovery"], d["repair_ms"], round(d["ticks_per_s"]))' "$out" 2>/dev/null)
  echo "$v: rc=$rc $got"
  set -- $got
  # On loopback, each process discovers only those it has topics with (robots never meet robots),
  # and a lost sample may wait 1 s for its repair (loopback loses only on a buffer overflow).
  if [ "$rc" -ne 0 ] || [ "${1:-}" != "$expected" ] || [ "${2:-}" != 11 ] || [ "${3:-}" != False ] || [ "${4:-}" != 0 ] ||
     [ "${5:-}" != roles ] || [ "${6:-}" != 1000 ]; then
    echo "FAIL launch $v"; fail=1
  fi
  if [ -n "$(left_over $d)" ]; then echo "FAIL $v: processes left"; fail=1; fi
  # Every body's counters reach the result (NAME.counters.json): in lock-step each of the 10 acted
  # on every tick, sent one Command per tick and skipped none.
  bodies=$(python3 -c '
import json, sys
d = json.loads(sys.argv[1]); b = d["bodies"]; n = 10 * d["ticks"]
w = d["messages"]  # what the world accepted: every Command and Pose the bodies say they sent
print("ok" if b["reported"] == 10 and b["ticks_acted"] == n and b["ticks_skipped"] == 0 and
      b["published"]["command"] == n == w["command"] and b["published"]["pose"] == w["pose"] and
      b["received"]["sense"] >= n else "bad", json.dumps(b))' "$out" 2>/dev/null)
  echo "$v bodies: $bodies"
  [ "${bodies%% *}" = ok ] || { echo "FAIL $v: body counters"; fail=1; }
done

# Without --timeout the limit comes from the scenario: 120 s of discovery, 5 s x 32 Hz at 2
# ticks/s, and a minute (lock-step under 20% loss once ran 1711 s against a fixed 1800). On the
# last launch's domain, which has ended: domains above 13 are the other tests'.
got=$(timeout 300 "$SWARM" launch "$SCEN" --mode lockstep --duration 5 --domain $d --json 2>/dev/null |
      python3 -c 'import json,sys; print(json.load(sys.stdin)["timeout_s"])' 2>/dev/null)
if [ "$got" != "260.0" ]; then echo "FAIL default timeout: ${got:-none}, wanted 260.0"; fail=1; else echo "ok   default timeout from the scenario: $got s"; fi

# Everyone discovering everyone by multicast (--discovery all), and Fast DDS's Discovery Server
# (the world serves, everyone else is its client), give the same log and leave no /dev/shm file.
for spec in "mixed all multicast, all" "fast server server"; do
  set -- $spec
  v=$1; mode=$2; shift 2; reported="$*"
  d=$((d + 1))
  out=$(timeout 300 "$SWARM" launch "$SCEN" --vendor "$v" --mode lockstep --discovery "$mode" --domain $d --json --timeout 240)
  got=$(python3 -c 'import json,sys; d=json.loads(sys.argv[1]); print(d["event_log_sha256"], d["discovery"], len(d["shm_leftovers"]))' "$out" 2>/dev/null)
  echo "$v, discovery $mode: $got"
  if [ "$got" != "$expected $reported 0" ]; then echo "FAIL launch --discovery $mode"; fail=1; fi
  if [ -n "$(left_over $d)" ]; then echo "FAIL --discovery $mode: processes left"; fail=1; fi
done

# The other algorithms as processes: moving depots (sightings, oracle, central trips), the ch. 6
# delivery network and the DDSA give the in-process log too.
for spec in "mpfa_dynamic ch5-small mixed" "mpfa_global_dynamic ch5-small fast" "mpfa_central ch5-small cyclone" \
            "mpfa_t ch6-small mixed" "mpfa_t ch6-small cyclone --traffic-rules" "ddsa ch5-small mixed"; do
  set -- $spec
  alg=$1; file="$SRC/scenarios/$2.yaml"; v=$3; extra=${4:-}  # traffic rules: depots sense neighbours
  d=$((d + 1))
  want=$("$SWARM" run "$file" --algorithm "$alg" $extra --json --quiet | python3 -c 'import json,sys; print(json.load(sys.stdin)["event_log_sha256"])')
  out=$(timeout 300 "$SWARM" launch "$file" --algorithm "$alg" $extra --vendor "$v" --mode lockstep --domain $d --json --timeout 240)
  rc=$?
  got=$(python3 -c 'import json,sys; d=json.loads(sys.argv[1]); print(d["event_log_sha256"], d["orphans"], len(d["shm_leftovers"]), d["processes"])' "$out" 2>/dev/null)
  set -- $got
  if [ "$rc" -ne 0 ] || [ "${1:-}" != "$want" ] || [ "${2:-}" != False ] || [ "${3:-}" != 0 ]; then
    echo "FAIL launch $alg $v $extra: rc=$rc got=${1:-none} want=$want"; fail=1
  else
    echo "ok   launch $alg $v $extra (${4:-?} processes, the engine's log)"
  fi
  if [ -n "$(left_over $d)" ]; then echo "FAIL $alg: processes left"; fail=1; fi
done

# Killed in lock-step: the world learns of each death only from the lapsed lease of the body's
# liveliness tokens (a killed process sends no goodbye), stops waiting for it, and loses nothing.
d=$((d + 1))
out=$(timeout 300 "$SWARM" launch "$SCEN" --vendor mixed --mode lockstep --domain $d --json --timeout 240 \
        --duration 60 --fault kill:depot-1@20 --fault kill:robot-carrying@30)
rc=$?
got=$(python3 -c '
import json, sys
d = json.loads(sys.argv[1])
print(sum("lost liveliness" in x for x in d["dead"]), d["resources_lost"], d["resources_duplicated"], d["stopped"])' "$out" 2>/dev/null)
set -- $got
if [ "$rc" -ne 0 ] || [ "${1:-}" != 2 ] || [ "${2:-}" != 0 ] || [ "${3:-}" != 0 ]; then
  echo "FAIL lock-step kill: rc=$rc dead-by-liveliness lost duplicated stopped = ${got:-none}"; fail=1
else
  echo "ok   lock-step kill: 2 deaths noticed by liveliness, nothing lost"
fi
if [ -n "$(left_over $d)" ]; then echo "FAIL lock-step kill: processes left"; fail=1; fi

# Another program's shared memory, made during a launch, is not the launcher's to remove (on
# the last launch's domain, which has ended).
foreign="swarmtest-foreign-$$"
json=$(mktemp)
timeout 300 "$SWARM" launch "$SCEN" --vendor mixed --mode realtime --duration 8 --domain $d --json --timeout 200 > "$json" 2>/dev/null &
lp=$!
wait_for_depot $d 100
sleep 2
echo x > "/dev/shm/$foreign"
wait $lp; rc=$?
got=$(python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); f=sys.argv[2]; print(f in d["shm_leftovers"], f in d["shm_left_alone"])' "$json" "$foreign" 2>/dev/null)
if [ "$rc" -ne 0 ] || [ ! -e "/dev/shm/$foreign" ] || [ "$got" != "False True" ]; then
  echo "FAIL foreign /dev/shm entry: rc=$rc exists=$([ -e "/dev/shm/$foreign" ] && echo yes || echo no) leftovers,left_alone=${got:-none}"; fail=1
else
  echo "ok   foreign /dev/shm entry survives the launch and is reported as left alone"
fi
rm -f "/dev/shm/$foreign" "$json"
if [ -n "$(left_over $d)" ]; then echo "FAIL foreign shm: processes left"; fail=1; fi

# Two swarms at once: the default domain steps past one another swarm holds, and asking for that
# domain is refused naming the port. B's default is 1 + its pid % 24; A takes that domain first
# and holds it well past B's start (5 s).
# B's domain must be one this script has finished with (1-13), not another test's (14 and up).
jb=$(mktemp)
for _ in $(seq 1 50); do
  ( sleep 5; exec "$SWARM" launch "$SCEN" --vendor cyclone --mode realtime --duration 10 --json --timeout 100 > "$jb" 2>/dev/null ) &
  b=$!
  db=$((1 + b % 24))
  [ "$db" -le 13 ] && break
  pkill -P $b sleep; kill $b 2>/dev/null; wait $b 2>/dev/null
done
timeout 120 "$SWARM" launch "$SCEN" --vendor fast --mode realtime --duration 15 --domain $db --json --timeout 100 > /dev/null 2>&1 &
a=$!
wait_for_depot $db 40
if [ -n "$(pgrep -f "swarm-depot .*--domain $db ")" ]; then
  check_out=$("$SWARM" launch "$SCEN" --domain $db --duration 1 2>&1); rc=$?
  if [ "$rc" -ne 2 ] || ! grep -q "is taken" <<<"$check_out"; then echo "FAIL taken domain: rc=$rc $check_out"; fail=1; else echo "ok   taken domain: $(tail -1 <<<"$check_out" | head -c 120)"; fi
else
  echo "note: domain $db was held by another swarm already; B must step past it all the same"
fi
wait $b; rcb=$?
wait $a
got=$(python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); print(d["domain"], d["resources_lost"])' "$jb" 2>/dev/null)
set -- $got
if [ "$rcb" -ne 0 ] || [ "${1:-$db}" = "$db" ] || [ "${2:-}" != 0 ]; then
  echo "FAIL two swarms: B rc=$rcb domain=${1:-none} (A's: $db)"; fail=1
else
  echo "ok   two swarms at once: B stepped from domain $db to $1"
fi
rm -f "$jb"

# A child that crashes mid-run: the launcher reports it, exits 1, and leaves nothing behind.
d=$((d + 1))
shm_before=$(ls /dev/shm | wc -l)
timeout 300 "$SWARM" launch "$SCEN" --vendor mixed --mode realtime --domain $d --json --timeout 200 > /dev/null 2>&1 &
lp=$!
victim=""
for _ in $(seq 1 100); do
  victim=$(pgrep -f "swarm-agent .*--domain $d .*--index 3( |$)" | head -1)
  [ -n "$victim" ] && break
  sleep 0.1
done
sleep 4
if [ -n "$victim" ]; then kill -SEGV "$victim"; fi
wait $lp; rc=$?
sleep 0.5
if [ "$rc" -eq 0 ] || [ -z "$victim" ]; then echo "FAIL crash: launcher rc=$rc victim=$victim"; fail=1; else echo "ok   crash: launcher rc=$rc"; fi
if [ -n "$(left_over $d)" ]; then echo "FAIL crash: processes left: $(left_over $d)"; fail=1; fi
if [ "$(ls /dev/shm | wc -l)" -gt "$shm_before" ]; then echo "FAIL crash: /dev/shm leftovers"; fail=1; fi

# Ctrl-C on the launcher: orderly teardown.
d=$((d + 1))
timeout 300 "$SWARM" launch "$SCEN" --vendor fast --mode realtime --domain $d --json --timeout 200 > /dev/null 2>&1 &
lp=$!
wait_for_depot $d 100
sleep 3
kill -INT $lp
wait $lp; rc=$?
sleep 0.5
if [ "$rc" -eq 0 ]; then echo "FAIL ctrl-c: launcher rc=0"; fail=1; else echo "ok   ctrl-c: launcher rc=$rc"; fi
if [ -n "$(left_over $d)" ]; then echo "FAIL ctrl-c: processes left"; fail=1; fi

# Ctrl-C while the processes are still being started (41 bodies at 5 a second: 8 s): the
# launcher stops starting them, and the world leaves its discovery at once (before: 8 s of
# starting, then 5 s until the world was killed).
d=$((d + 1))
t0=$(date +%s)
timeout 120 "$SWARM" launch "$SRC/scenarios/bench-realtime.yaml" --robots 25 --start-rate 5 --vendor cyclone \
  --mode realtime --domain $d --json --timeout 100 > /dev/null 2>&1 &
lp=$!
wait_for_depot $d 100
sleep 1
kill -INT $lp
wait $lp; rc=$?
took=$(( $(date +%s) - t0 ))
started=$(left_over $d | wc -l)
if [ "$rc" -eq 0 ] || [ "$took" -gt 4 ]; then echo "FAIL ctrl-c while starting: rc=$rc after $took s"; fail=1; else echo "ok   ctrl-c while starting: rc=$rc after $took s"; fi
if [ "$started" -gt 0 ]; then echo "FAIL ctrl-c while starting: processes left"; fail=1; fi
exit $fail
