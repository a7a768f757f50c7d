#!/usr/bin/env bash
# The live view in a real browser (headless Chromium, tests/view_probe.py): a real-time launch
# with a depot killed shows every robot, shows the depot dead within 2 s of the world declaring
# it, every process's messages a second, and a robot's lapse survived (stopped for between one
# and two leases); its kept folder replays with `swarm view`; a lock-step launch watched by the
# browser has the same event log as the in-process run and shows the depots' pheromone
# waypoints; `swarm run --view` shows the in-process run. Screenshots go to OUT. Exit 77 where
# Chromium cannot start.
# usage: view_test.sh SWARM SRC OUT [DOMAIN]
set -u
SWARM="$1"; SRC="$2"; OUT="$3"; DOMAIN="${4:-16}"
SCEN="$SRC/scenarios/ch5-small.yaml"
PROBE="$SRC/tests/view_probe.py"
mkdir -p "$OUT"
command -v chromium > /dev/null || { echo "SKIP: no chromium (apt-get install chromium)"; exit 77; }
free_port() { python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'; }
fail=0
pids=()
cleanup() { for p in "${pids[@]}"; do kill "$p" 2> /dev/null; done; }
trap cleanup EXIT

# 1. Real time, depot-0 killed at 8 s: all 8 robots shown, depot-0 shown dead within 2 s; all 11
# processes seen sending and receiving; robot-3 stopped for 1.5 s (the lease is 1 s): its lapse
# survived on the timeline.
port=$(free_port)
timeout 150 "$SWARM" launch "$SCEN" --mode realtime --duration 20 --domain "$DOMAIN" --keep \
  --view "$port" --view-linger 2 --fault kill:depot-0@8 --fault stop:robot-3@4 --fault cont:robot-3@5.5 \
  --json > "$OUT/realtime.json" 2> "$OUT/realtime.err" &
launch=$!; pids+=($launch)
sleep 1
mkdir -p "$OUT/realtime"
state=$(timeout 120 python3 "$PROBE" "http://127.0.0.1:$port/" "$OUT/realtime" --robots 8 --dead-depot 0 \
  --busy 11 --lapses 1 --timeout 90)
rc=$?
[ $rc -eq 77 ] && { echo "SKIP: chromium cannot start"; exit 77; }
lag=$(echo "$state" | python3 -c 'import json,sys; print(json.loads(json.load(sys.stdin)["deadShownMs"]).get("0", -1))' 2> /dev/null)
if [ $rc -eq 0 ] && [ -n "$lag" ] && [ "$lag" -ge 0 ] && [ "$lag" -le 2000 ]; then
  echo "ok   real time: 8 robots shown, depot-0 shown dead $lag ms after the world's frame said so," \
    "11 processes sending and receiving, robot-3's lapse survived"
else
  echo "FAIL real time: rc=$rc state=$state"; fail=1
fi
wait $launch; lrc=$?
folder=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1])).get("run_folder", ""))' "$OUT/realtime.json" 2> /dev/null)
[ $lrc -eq 0 ] || { echo "FAIL real time launch: rc=$lrc"; tail -5 "$OUT/realtime.err"; fail=1; }

# 2. The kept folder replayed: the same robots, depot-0 dead again.
if [ -n "$folder" ] && [ -f "$folder/frames.jsonl" ]; then
  port=$(free_port)
  "$SWARM" view "$folder" --port "$port" 2> "$OUT/replay.err" &
  viewer=$!; pids+=($viewer)
  sleep 0.5
  mkdir -p "$OUT/replay"
  if state=$(timeout 60 python3 "$PROBE" "http://127.0.0.1:$port/" "$OUT/replay" --robots 8 --dead-depot 0 \
               --lapses 1 --timeout 40) &&
     echo "$state" | grep -q '"mode": "replay"' && echo "$state" | grep -q '"faults": "3"'; then
    echo "ok   replay of $folder: 8 robots, depot-0 dead, the 3 faults and the lapse on the timeline"
  else
    echo "FAIL replay: $state"; fail=1
  fi
  kill $viewer; wait $viewer 2> /dev/null
else
  echo "FAIL real time: no frames.jsonl in the kept run folder '$folder'"; fail=1
fi
[ -n "$folder" ] && rm -rf "$folder"

# 3. Lock-step with a browser watching: the same event log as without a view, which for
# lock-step is the in-process engine's (launch_lockstep_equals_run). Its robots lay pheromone
# waypoints readily (in process the first is at 15 s), which the page shows from the depots'
# records.
LAYING="$OUT/ch5-small-laying.yaml"
sed 's/rate_of_laying_pheromone: .*/rate_of_laying_pheromone: 2.0/' "$SCEN" > "$LAYING"
plain=$("$SWARM" run "$LAYING" --duration 200 --json --quiet |
        python3 -c 'import json,sys; print(json.load(sys.stdin)["event_log_sha256"])')
port=$(free_port)
# The browser first, so that it watches from the start (200 s simulated: a few seconds).
mkdir -p "$OUT/lockstep"
timeout 60 python3 "$PROBE" "http://127.0.0.1:$port/" "$OUT/lockstep" --robots 8 --running --pheromones \
  --busy 11 --timeout 40 > "$OUT/lockstep.page" &
probe=$!; pids+=($probe)
sleep 2
timeout 200 "$SWARM" launch "$LAYING" --mode lockstep --duration 200 --domain "$DOMAIN" --view "$port" \
  --view-linger 3 --json > "$OUT/lockstep.json" 2> "$OUT/lockstep.err"
wait $probe; prc=$?
viewed=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["event_log_sha256"])' "$OUT/lockstep.json" 2> /dev/null)
if [ $prc -eq 0 ] && [ -n "$plain" ] && [ "$plain" = "$viewed" ]; then
  echo "ok   lock-step watched by a browser: event log $viewed, as without a view; pheromone" \
    "waypoints and 11 processes sending and receiving shown"
else
  echo "FAIL lock-step with a view: probe rc=$prc ($(cat "$OUT/lockstep.page")), sha256 $viewed against $plain"; fail=1
fi

# 4. In process: swarm run --view, depot-0 killed at 10 s simulated.
port=$(free_port)
"$SWARM" run "$SCEN" --duration 30 --view "$port" --speed 10 --view-linger 20 \
  --fault kill:depot-0@10 > "$OUT/run.out" 2> "$OUT/run.err" &
run=$!; pids+=($run)
sleep 0.5
mkdir -p "$OUT/run"
if timeout 60 python3 "$PROBE" "http://127.0.0.1:$port/" "$OUT/run" --robots 8 --dead-depot 0 --timeout 30 > /dev/null; then
  echo "ok   swarm run --view: 8 robots, depot-0 dead"
else
  echo "FAIL swarm run --view"; fail=1
fi
kill $run; wait $run 2> /dev/null

if pgrep -f "swarm-(world|agent|depot) .*--domain $DOMAIN " > /dev/null; then echo "FAIL processes left"; fail=1; fi
echo "screenshots: $OUT/*/view.png"
exit $fail
