#!/usr/bin/env bash
# What one lock-step tick of ch. 5 set 1 as processes (24 robots + 4 depots + the world) costs
# the host, per vendor mix: UDP datagrams and context switches per tick. These vary far less
# than ticks per second on a shared VM, so they show what a transport change bought. Each is the
# marginal cost: a run of 3T simulated seconds minus one of T, so discovery and start-up cancel.
# Both counters are host-wide (/proc/net/snmp Udp InDatagrams, /proc/stat ctxt): run it on an
# otherwise quiet machine. Usage: bench/launch_traffic.sh [T_SECONDS] [VENDOR...]
set -euo pipefail
cd "$(dirname "$0")/.."
T="${1:-30}"; shift || true
VENDORS=("$@"); [ ${#VENDORS[@]} -gt 0 ] || VENDORS=(cyclone fast mixed)
datagrams() { awk '/^Udp:/ { if (++n == 2) print $2 }' /proc/net/snmp; }
switches() { awk '/^ctxt/ { print $2 }' /proc/stat; }
printf "%-8s %16s %18s %12s\n" vendor datagrams/tick ctx_switches/tick ticks/s
d=36
for v in "${VENDORS[@]}"; do
  rows=()
  for sim in "$T" "$((3 * T))"; do
    d=$((d + 1))
    g0=$(datagrams); c0=$(switches)
    ticks=$(build/bin/swarm launch scenarios/ch5-set1.yaml --vendor "$v" --mode lockstep --duration "$sim" \
              --domain $d --json | python3 -c 'import json,sys; r=json.loads(sys.stdin.read()); print(r["ticks"], r["ticks_per_s"])')
    rows+=("$ticks $(( $(datagrams) - g0 )) $(( $(switches) - c0 ))")
  done
  python3 -c '
import sys
(t1, r1, g1, c1), (t2, r2, g2, c2) = [list(map(float, row.split())) for row in sys.argv[2:4]]
print("%-8s %16.1f %18.1f %12.0f" % (sys.argv[1], (g2 - g1) / (t2 - t1), (c2 - c1) / (t2 - t1), r2))' "$v" "${rows[@]}"
done
