#!/usr/bin/env bash
# Three emulated hosts (network namespaces joined by swarm's own router, which applies netem:
# these kernels have no sch_netem), 10% loss and 50 ms delay between them, unicast discovery.
#  1. lock-step, mixed vendors, a short liveliness lease: the event log equals the engine's;
#  2. real time: the run completes with nothing lost or duplicated, with a depot killed and a
#     host partitioned and healed on the way.
# Skipped (77) where namespaces or TUN devices cannot be made. No namespace may be left.
set -u
SWARM="$1"; SRC="$2"; DOMAIN="${3:-38}"
SCEN="$SRC/scenarios/ch5-small.yaml"
if [ "$(id -u)" -ne 0 ] || [ ! -c /dev/net/tun ] || ! command -v ip > /dev/null; then
  echo "skipped: --netns needs root, /dev/net/tun and iproute2"; exit 77
fi
before=$(ip netns list | grep -c '^swarm-' || true)
fail=0
# Lock-step with a 0.3 s liveliness lease, so that lost tokens make live bodies' leases lapse
# (a few per run): none may be taken for dead, or the run forks from the engine's.
SHORT=$(mktemp /tmp/swarm-netns-XXXXXX.yaml)
trap 'rm -f "$SHORT"' EXIT
sed 's/^timing:/radio: {liveliness_lease_s: 0.3}\ntiming:/' "$SCEN" > "$SHORT"
want=$("$SWARM" run "$SHORT" --duration 5 --json --quiet | python3 -c 'import json,sys; print(json.load(sys.stdin)["event_log_sha256"])')
out=$(timeout 600 "$SWARM" launch "$SHORT" --duration 5 --vendor mixed --mode lockstep --netns --domain "$DOMAIN" \
      --fault netem:loss=10%,delay=50ms:all@0 --timeout 500 --json)
rc=$?
python3 - "$out" "$want" "$rc" <<'PY' || fail=1
import json, sys
out, want, rc = sys.argv[1], sys.argv[2], int(sys.argv[3])
try:
    j = json.loads(out)
except Exception:
    print("FAIL lock-step: launch exit %d, no result" % rc); sys.exit(1)
r = j["netns"]["router"]
print("lock-step over %d hosts: %.1f ticks/s, packets sent %d, lost %d, lapses survived %d; sha %s "
      "(in process %s)" %
      (j["netns"]["hosts"], j["ticks_per_s"], sum(h["sent"] for h in r), sum(h["lost"] for h in r),
       j["lapses_survived"], j["event_log_sha256"][:12], want[:12]))
# Across namespaces, where loss is emulated, a lost sample waits at most 20 ms for a heartbeat.
ok = rc == 0 and j["event_log_sha256"] == want and sum(h["lost"] for h in r) > 0 and not j["dead"] and j["repair_ms"] == 20
print("ok   lock-step equals the engine under loss" if ok else
      "FAIL lock-step: exit %d, dead %s, repair_ms %s" % (rc, j["dead"], j["repair_ms"]))
sys.exit(0 if ok else 1)
PY
DOMAIN=$((DOMAIN + 1))
out=$(timeout 600 "$SWARM" launch "$SCEN" --duration 40 --vendor mixed --mode realtime --netns --domain "$DOMAIN" \
      --fault netem:loss=10%,delay=50ms:all@0 --fault kill:depot-1@10 --fault partition:robot-1@15 \
      --fault heal:all@25 --timeout 500 --json)
rc=$?
python3 - "$out" "$rc" <<'PY' || fail=1
import json, sys
out, rc = sys.argv[1], int(sys.argv[2])
try:
    j = json.loads(out)
except Exception:
    print("FAIL real time: launch exit %d, no result" % rc); sys.exit(1)
r = j["netns"]["router"]
print("real time: collected %d, lost %d, duplicated %d, packets lost %d, partitioned %d, deaths %d, rejoins %d" %
      (j["resources_collected"], j["resources_lost"], j["resources_duplicated"], sum(h["lost"] for h in r),
       sum(h["partitioned"] for h in r), j["deaths"], j["rejoins"]))
ok = (rc == 0 and j["checker"]["ok"] and j["resources_lost"] == 0 and j["resources_duplicated"] == 0
      and sum(h["partitioned"] for h in r) > 0)
print("ok   real time under loss, a kill and a partition" if ok else
      "FAIL real time: exit %d, checker %s" % (rc, j["checker"]))
sys.exit(0 if ok else 1)
PY
after=$(ip netns list | grep -c '^swarm-' || true)
if [ "$after" -gt "$before" ]; then echo "FAIL namespaces left: $(ip netns list | grep '^swarm-')"; fail=1; fi
[ "$fail" -eq 0 ] && echo PASS
exit $fail
