#!/usr/bin/env bash
# swarm launch --secure: every process authenticates with its own certificate, may use only its
# role's topics, and encrypts. Lock-step over each vendor must still give the in-process
# event_log_sha256. A rogue participant without a certificate, or with one from CAs of its own,
# must deliver nothing and read nothing; one with robot-3's genuine files must be refused by
# access control what robot-3 may not do (read robot-5's Sense, write a Sense to it, write a depot
# status). The same rogues in the same swarm without --secure are heard and read the swarm.
# Secure real time (mixed) loses nothing; secure lock-step over 3 emulated hosts (--netns, where
# root) gives the engine's log.
set -u
SWARM="$1"; SRC="$2"; DOMAIN="${3:-19}"
SCEN="$SRC/scenarios/ch5-small.yaml"
DUR=60
want=$("$SWARM" run "$SCEN" --duration $DUR --json --quiet | python3 -c 'import json,sys; print(json.load(sys.stdin)["event_log_sha256"])')
echo "in-process: $want"
fail=0
left_over() { pgrep -f "swarm-(world|agent|depot|rogue) .*--domain $1 " || true; }
for v in fast cyclone mixed; do
  out=$(timeout 300 "$SWARM" launch "$SCEN" --duration $DUR --vendor $v --mode lockstep --secure \
        --domain "$DOMAIN" --timeout 200 --json)
  rc=$?
  got=$(python3 -c 'import json,sys; d=json.loads(sys.argv[1]); print(d["event_log_sha256"], d["resources_lost"], d["orphans"], d["secure"])' "$out" 2>/dev/null)
  set -- $got
  if [ "$rc" -ne 0 ] || [ "${1:-}" != "$want" ] || [ "${2:-}" != 0 ] || [ "${3:-}" != False ] || [ "${4:-}" != True ]; then
    echo "FAIL secure lock-step $v: rc=$rc got=${got:-none}"; fail=1
  else
    echo "ok   secure lock-step $v: the engine's log"
  fi
  [ -n "$(left_over $DOMAIN)" ] && { echo "FAIL $v: processes left"; fail=1; }
done
# Real time, mixed: the run ends with nothing lost and nobody dead; late commands stay under 10%
# (1.8-4.4% on a loaded 2-core machine: a test of working, not of speed, which the benchmarks give).
out=$(timeout 300 "$SWARM" launch "$SCEN" --duration 20 --vendor mixed --mode realtime --secure \
      --domain "$DOMAIN" --timeout 200 --json)
rc=$?
python3 - "$out" "$rc" <<'PY' || fail=1
import json, sys
try:
    j = json.loads(sys.argv[1])
except Exception:
    print("FAIL secure real time mixed: launch exit %s, no result" % sys.argv[2]); sys.exit(1)
late = 100.0 * j["late_commands"] / (j["ticks"] * (j["processes"] - 1))
ok = sys.argv[2] == "0" and j["resources_lost"] == 0 and j["resources_duplicated"] == 0 and not j["dead"] and late < 10
print("%s secure real time mixed: %d ticks, late commands %.2f%%, discovery %.1f s, lost %d, dead %s" %
      ("ok  " if ok else "FAIL", j["ticks"], late, j["discovery_s"], j["resources_lost"], j["dead"]))
sys.exit(0 if ok else 1)
PY
# Lock-step across 3 emulated hosts (network namespaces), mixed: the engine's log.
if [ "$(id -u)" -eq 0 ] && [ -c /dev/net/tun ] && command -v ip > /dev/null; then
  want5=$("$SWARM" run "$SCEN" --duration 5 --json --quiet | python3 -c 'import json,sys; print(json.load(sys.stdin)["event_log_sha256"])')
  got=$(timeout 300 "$SWARM" launch "$SCEN" --duration 5 --vendor mixed --mode lockstep --netns --secure \
        --domain "$DOMAIN" --timeout 200 --json | python3 -c 'import json,sys; print(json.load(sys.stdin)["event_log_sha256"])' 2>/dev/null)
  if [ "$got" = "$want5" ]; then echo "ok   secure lock-step mixed over 3 emulated hosts: the engine's log"
  else echo "FAIL secure lock-step mixed --netns: got ${got:-no result}"; fail=1; fi
else
  echo "note: secure --netns not run (needs root, /dev/net/tun and iproute2)"
fi
# The scenario's security block: data signed only, one topic neither signed nor encrypted.
TMPD=$(mktemp -d /tmp/secure-launch.XXXXXX)
trap 'rm -rf "$TMPD"' EXIT
{ cat "$SCEN"; printf 'security:\n  data_protection: sign\n  topics:\n    - {topic: swarm_pose, protection: none}\n'; } > "$TMPD/signed.yaml"
out=$(timeout 300 "$SWARM" launch "$TMPD/signed.yaml" --duration $DUR --vendor mixed --mode lockstep --secure \
      --domain "$DOMAIN" --timeout 200 --json --keep)
rc=$?
got=$(python3 -c 'import json,sys; d=json.loads(sys.argv[1]); print(d["event_log_sha256"], d["run_folder"])' "$out" 2>/dev/null)
set -- $got
if [ "$rc" -ne 0 ] || [ "${1:-}" != "$want" ] || ! grep -q "<data_protection_kind>SIGN" "${2:-/none}/security/governance.p7s" \
   || ! grep -q "<topic_expression>swarm_pose</topic_expression>" "${2:-/none}/security/governance.p7s"; then
  echo "FAIL secure lock-step mixed, signed data: rc=$rc got=${got:-none}"; fail=1
else
  echo "ok   secure lock-step mixed, data signed and swarm_pose unprotected: the engine's log"
fi
[ -n "${2:-}" ] && case "$2" in /tmp/swarm-launch-*) rm -rf "$2";; esac
# The rogue (Fast DDS and Cyclone at once, each in a swarm of its own: lock-step gives the same
# log under any load) with and without --secure (the plain forging rogue, unrefused, is
# launch_rogue's).
RDOMAIN=$((DOMAIN - 3))  # no other test runs beside this one (RUN_SERIAL)
for secure in --secure "--secure --rogue-identity foreign-ca" \
              "--rogue-identity stolen-robot-key" "--secure --rogue-identity stolen-robot-key"; do
  for rogue in cyclone fast; do
    d=$DOMAIN; [ "$rogue" = fast ] && d=$RDOMAIN
    (timeout 300 "$SWARM" launch "$SCEN" --duration $DUR --vendor mixed --mode lockstep $secure \
       --rogue $rogue --rogue-seconds 8 --domain "$d" --timeout 200 --json > "$TMPD/rogue-$rogue.json"
     echo $? > "$TMPD/rogue-$rogue.rc") &
  done
  wait
  for rogue in cyclone fast; do
    python3 - "$(cat "$TMPD/rogue-$rogue.json")" "$want" "$rogue" "${secure:-plain}" "$(cat "$TMPD/rogue-$rogue.rc")" <<'PY' || fail=1
import json, sys
out, want, rogue, mode, rc = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4], int(sys.argv[5])
try:
    j = json.loads(out)
except Exception:
    print("FAIL rogue %s %s: launch exit %d, no result" % (rogue, mode, rc)); sys.exit(1)
heard = sum(j["rejected"][k] + j["rejected_by_bodies"][k] for k in ("forged", "invalid", "unknown", "out_of_time"))
r = j.get("rogue", {})
print("rogue %s, %s: %s, rejected by world and bodies %d" % (rogue, mode, r, heard))
problems = []
if rc != 0: problems.append("exit %d" % rc)
if j["event_log_sha256"] != want: problems.append("the run's log differs from the engine's")
secure = mode.startswith("--secure")
stolen = mode.endswith("stolen-robot-key")
if not (secure and stolen) and r.get("sent", 0) == 0: problems.append("the rogue sent nothing")
matched, read, denied = r.get("matched_readers", -1), r.get("samples_read", -1), r.get("denied_endpoints", -1)
if secure:
    if heard != 0: problems.append("%d rogue samples reached the swarm" % heard)
    if matched != 0: problems.append("the rogue's writers matched %s readers" % matched)
    if read != 0: problems.append("the rogue read %s of the swarm's samples" % read)
    if denied != (3 if stolen else 0): problems.append("%s of the rogue's endpoints refused" % denied)
else:
    if heard == 0: problems.append("the rogue was not heard without security")
    if matched <= 0: problems.append("the rogue's writers matched no reader without security")
    if read <= 0: problems.append("the rogue read nothing without security")
    if denied != 0: problems.append("%s endpoints refused without security" % denied)
for p in problems: print("FAIL rogue %s %s: %s" % (rogue, mode, p))
sys.exit(1 if problems else 0)
PY
  done
  [ -n "$(left_over $DOMAIN)$(left_over $RDOMAIN)" ] && { echo "FAIL rogue: processes left"; fail=1; }
done
[ "$fail" -eq 0 ] && echo PASS
exit $fail
