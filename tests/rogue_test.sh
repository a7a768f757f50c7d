#!/usr/bin/env bash
# A rogue participant (swarm-rogue) publishes forged and invalid messages on every topic during
# a lock-step run (other bodies' ids from its own writers, NaN and infinite numbers, over-speed
# commands, unknown enums and ids, ticks from the past and far future, 5000-waypoint lists,
# floods of 200). Nothing may crash, world and bodies must count their rejections, and the run's
# event log must be the in-process engine's, bit for bit.
set -u
SWARM="$1"; SRC="$2"; DOMAIN="${3:-34}"
SCEN="$SRC/scenarios/ch5-small.yaml"
want=$("$SWARM" run "$SCEN" --duration 300 --json --quiet | python3 -c 'import json,sys; print(json.load(sys.stdin)["event_log_sha256"])')
echo "in-process: $want"
fail=0
for rogue in fast cyclone; do
  DOMAIN=$((DOMAIN + 1))
  out=$(timeout 400 "$SWARM" launch "$SCEN" --duration 300 --vendor mixed --mode lockstep --rogue "$rogue" \
        --rogue-seconds 12 --domain "$DOMAIN" --timeout 300 --json)
  rc=$?
  python3 - "$out" "$want" "$rogue" "$rc" <<'PY' || fail=1
import json, sys
out, want, rogue, rc = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4])
try:
    j = json.loads(out)
except Exception:
    print("FAIL rogue %s: launch exit %d, no result" % (rogue, rc)); sys.exit(1)
w, b = j["rejected"], j["rejected_by_bodies"]
print("rogue %s: %s; world rejected %s; bodies rejected %s; dead %s" % (rogue, j.get("rogue"), w, b, j["dead"]))
problems = []
if rc != 0: problems.append("exit %d" % rc)
if j["event_log_sha256"] != want: problems.append("the run's log differs from the engine's")
if j["dead"]: problems.append("bodies died: %s" % j["dead"])
for who, r in (("world", w), ("bodies", b)):
    for reason in ("forged", "invalid", "unknown", "out_of_time"):
        if r[reason] == 0: problems.append("%s rejected no %s message" % (who, reason))
    # The rogue never says hello: none of its forgeries may pass for a restarted body's.
    if r.get("before_rebind", 0) != 0: problems.append("%s counted %d rogue samples as a restart's" % (who, r["before_rebind"]))
if "rogue" not in j: problems.append("the rogue never reported")
# Without DDS Security nothing keeps it out: the control for launch_secure's refusals.
r = j.get("rogue", {})
if r.get("matched_readers", 0) <= 0: problems.append("the rogue's writers matched no reader")
if r.get("samples_read", 0) <= 0: problems.append("the rogue read nothing")
if r.get("denied_endpoints", -1) != 0: problems.append("endpoints refused without security")
if j["orphans"] or j["shm_leftovers"]: problems.append("left behind")
for p in problems: print("FAIL rogue %s: %s" % (rogue, p))
sys.exit(1 if problems else 0)
PY
  if pgrep -f "swarm-(world|agent|depot|rogue) .*--domain $DOMAIN " > /dev/null; then echo "FAIL processes left"; fail=1; fi
done
[ "$fail" -eq 0 ] && echo PASS
exit $fail
