#!/usr/bin/env bash
# Faults in a real distributed run (issue: fault injection): ch. 5 set 1 in real time, mixed
# vendors; two depots killed at different times, a robot killed while it carries, a depot
# stopped and continued. The run must complete with nothing lost or duplicated; robots, which
# learn of a death only near the depot (its silence, a refused drop), must turn away from dead
# depots and never come back to one that refused them; nothing may be left behind. Then kills
# from outside the launcher, survived the same way.
set -u
SWARM="$1"; SRC="$2"; DOMAIN="${3:-30}"
OUT=$(mktemp -d /tmp/swarm-fault-test-XXXXXX)
trap 'rm -rf "$OUT"' EXIT
shm_before=$(ls /dev/shm | wc -l)
timeout 400 "$SWARM" launch "$SRC/scenarios/ch5-set1.yaml" --vendor mixed --mode realtime --duration 60 \
  --domain "$DOMAIN" --timeout 300 --out "$OUT" --json \
  --fault kill:depot-1@20 --fault kill:robot-carrying@25 --fault kill:depot-3@30 \
  --fault stop:depot-2@35 --fault cont:depot-2@45 > "$OUT/result.json"
rc=$?
echo "swarm launch exit $rc"
python3 - "$OUT/result.json" "$OUT" <<'PY'
import glob, json, os, sys
j = json.loads(open(sys.argv[1]).read())
c = j["checker"]
hist = open(glob.glob(sys.argv[2] + "/history-s*.log")[0]).read().splitlines()
kinds = [l.split()[1] for l in hist if len(l.split()) > 1]
turned = c["reroutes"] - c["reroutes_unfinished"] - c["reroutes_outlasted"]
print("collected %d, lost %d, duplicated %d; %d robots heading for a dead depot: %d turned away (the last "
      "%.2f s after the fault), %d outlasted it, %d still on the way at the end; %d refusals, %d repeated; "
      "deaths %d, rejoins %d" %
      (j["resources_collected"], j["resources_lost"], j["resources_duplicated"], c["reroutes"], turned,
       j["max_reroute_s"], c["reroutes_outlasted"], c["reroutes_unfinished"], c["refusals"],
       c["repeat_refusals"], j["deaths"], j["rejoins"]))
print("faults:", [(f["action"], f["target"], round(f["sim_s"], 2), round(f["wall_s"], 2)) for f in j["fault_history"]])
problems = []
if not c["ok"]: problems.append("checker: %s" % c)
if j["resources_lost"] or j["resources_duplicated"]: problems.append("lost or duplicated")
if c["reroutes"] < 1: problems.append("no robot was heading for a killed depot: nothing shown")
if turned < 1: problems.append("no robot turned away from a dead depot")
if c["repeat_refusals"]: problems.append("%d robots went back to a dead depot that had refused them" % c["repeat_refusals"])
if len(j["fault_history"]) != 5: problems.append("%d faults applied" % len(j["fault_history"]))
if "fault_drop" not in kinds: problems.append("the killed robot carried nothing")
if j["deaths"] < 4 or j["rejoins"] < 1: problems.append("deaths %d rejoins %d" % (j["deaths"], j["rejoins"]))
if j["orphans"] or j["shm_leftovers"]: problems.append("left behind: orphans %s shm %s" % (j["orphans"], j["shm_leftovers"]))
# Where the ticks' time went: every Command's delay measured, every late one attributed.
t = j["timing_ms"]
if not (0 < t["command_delay"]["p50"] <= t["command_delay"]["p99"] <= t["command_delay"]["max"]):
    problems.append("command delays: %s" % t["command_delay"])
if j["late_commands_of"]["robots"] + j["late_commands_of"]["depots"] != j["late_commands"]:
    problems.append("late commands %s of %d" % (j["late_commands_of"], j["late_commands"]))
# The real-time world runs SCHED_FIFO exactly where it is permitted (as it is to this process).
try:
    os.sched_setscheduler(0, os.SCHED_FIFO, os.sched_param(1))
    os.sched_setscheduler(0, os.SCHED_OTHER, os.sched_param(0))
    may_fifo = True
except PermissionError:
    may_fifo = False
if j["world_scheduling"] != ("fifo" if may_fifo else "other"):
    problems.append("world_scheduling %s, FIFO %spermitted" % (j["world_scheduling"], "" if may_fifo else "not "))
for p in problems: print("FAIL", p)
sys.exit(1 if problems else 0)
PY
ok=$?

# Killed from outside, as a user's own chaos tool does it (kill -9 of a robot and of a depot,
# kill -TERM of another robot), in the same run as a kill and a much later restart of a depot
# and of a robot by the launcher (the restart once found its target "not running" and did
# nothing). The run goes on; each death is in the history, the external ones with their wall
# time; the restarted bodies rejoin and the checker counts the rejoins. robot-0 is stopped while
# the restarted depot says its first hellos, so its reader matches the new writers late; it once
# refused that depot's samples as forged to the end (12 in one run).
D2=$((DOMAIN + 3))  # 15 is the rogue test's, 20 and up the interop test's
timeout 200 "$SWARM" launch "$SRC/scenarios/ch5-small.yaml" --vendor mixed --mode realtime --duration 45 \
  --domain "$D2" --timeout 150 --json --fault kill:depot-0@8 --fault kill:robot-1@9 \
  --fault restart:depot-0@22 --fault restart:robot-1@24 --fault stop:robot-0@22 --fault cont:robot-0@32 \
  > "$OUT/external.json" &
lp=$!
for _ in $(seq 1 100); do
  [ -n "$(pgrep -f "swarm-agent .*--domain $D2 .*--index 5( |$)")" ] && break
  sleep 0.1
done
sleep 5
kill -KILL $(pgrep -f "swarm-agent .*--domain $D2 .*--index 5( |$)") 2>/dev/null
sleep 2
kill -KILL $(pgrep -f "swarm-depot .*--domain $D2 .*--index 1( |$)") 2>/dev/null
kill -TERM $(pgrep -f "swarm-agent .*--domain $D2 .*--index 2( |$)") 2>/dev/null
wait $lp; rc2=$?
python3 - "$OUT/external.json" "$rc2" <<'PY' || ok=1
import json, sys
rc = int(sys.argv[2])
try:
    j = json.loads(open(sys.argv[1]).read())
except ValueError:
    print("FAIL external kills and restarts: exit %d and no JSON" % rc); sys.exit(1)
c = j["checker"]
ext = [(f["target"], f["note"], round(f["wall_s"], 2)) for f in j["fault_history"] if f["note"].startswith("external")]
forged = (j.get("rejected", {}).get("forged"), j.get("rejected_by_bodies", {}).get("forged"))
print("external kills and restarts: exit %d, external %s; notes %s; deaths %s, rejoins %s, lost %d, "
      "duplicated %d, checker ok %s, faults %s; forged (world, bodies) %s, before a rebinding %s" %
      (rc, ext, [f["note"] for f in j["fault_history"]], c.get("deaths"), c.get("rejoins"),
       j["resources_lost"], j["resources_duplicated"], c["ok"], c["faults"], forged,
       j.get("rejected_by_bodies", {}).get("before_rebind")))
problems = []
if rc != 0: problems.append("exit %d" % rc)
if sorted(t for t, _, _ in ext) != ["depot-1", "robot-2", "robot-5"]: problems.append("recorded %s" % ext)
if any(w <= 0 for _, _, w in ext): problems.append("no wall time")
if j["resources_lost"] or j["resources_duplicated"] or not c["ok"] or c["faults"] != 9:
    problems.append("checker %s" % c)
# 3 external deaths, the 2 killed and the stopped robot-0 (its lease lapsed); 3 of them rejoin.
if c.get("deaths") != 6 or c.get("rejoins") != 3: problems.append("deaths %s rejoins %s" % (c.get("deaths"), c.get("rejoins")))
# A restart is no attack: it adds nothing to the forged counters (once 131 and 246).
if forged != (0, 0): problems.append("forged %s" % (forged,))
for p in problems: print("FAIL external kills and restarts:", p)
sys.exit(1 if problems else 0)
PY
if pgrep -f "swarm-(world|agent|depot) .*--domain $D2 " > /dev/null; then echo "FAIL external kills: processes left"; ok=1; fi

D3=$((DOMAIN + 4))
# The world killed: exit 6, not a crash's 1, and a JSON holding the history up to its death,
# checked (nothing lost so far; no end line, since the run did not end).
timeout 200 "$SWARM" launch "$SRC/scenarios/ch5-small.yaml" --vendor mixed --mode realtime --duration 40 \
  --domain "$D3" --timeout 150 --json --fault kill:world@10 > "$OUT/world.json"
rc4=$?
python3 - "$OUT/world.json" "$rc4" <<'PY' || ok=1
import json, sys
raw = open(sys.argv[1]).read()
j = json.loads(raw) if raw.strip() else {}
c = j.get("checker", {})
print("kill:world: exit %s, %s; checker lost %s, ended %s, picked up %s" %
      (sys.argv[2], j.get("world_died"), c.get("lost"), c.get("ended"), c.get("picked_up")))
if sys.argv[2] != "6" or "world_died" not in j or c.get("lost") != 0 or c.get("ended") is not False or not c.get("placed"):
    print("FAIL kill:world"); sys.exit(1)
PY
if pgrep -f "swarm-(world|agent|depot) .*--domain $D3 " > /dev/null; then echo "FAIL kill:world: processes left"; ok=1; fi
if pgrep -f "swarm-(world|agent|depot) .*--domain $DOMAIN " > /dev/null; then echo "FAIL processes left"; ok=1; fi
if [ "$(ls /dev/shm | wc -l)" -gt "$shm_before" ]; then echo "FAIL /dev/shm files left"; ok=1; fi
[ "$rc" -eq 0 ] && [ "$ok" -eq 0 ] && echo "PASS" && exit 0
exit 1
