#!/usr/bin/env bash
# What one lock-step tick of ch. 5 set 1 as processes (24 robots + 4 depots + the world) costs
# the host, per vendor mix: UDP datagrams, context switches and system calls (when `perf` can
# count the raw_syscalls tracepoint, root) per tick. These vary far less
# than ticks per second on a shared VM, so they show what a transport change bought. Each is the
# marginal cost: a run of 3T simulated seconds minus one of T, so discovery and start-up cancel.
# The counters are host-wide (/proc/net/snmp Udp InDatagrams, /proc/stat ctxt, perf -a): run it
# on an otherwise quiet machine. Usage: bench/launch_traffic.sh [T_SECONDS] [VENDOR...]
# SWARM_SYSCALL_SHORTCUTS=off in the environment runs without transport/dds/fast_syscalls.cpp.
set -euo pipefail
cd "$(dirname "$0")/.."
T="${1:-30}"; shift || true
VENDORS=("$@"); [ ${#VENDORS[@]} -gt 0 ] || VENDORS=(cyclone fast mixed)
datagrams() { awk '/^Udp:/ { if (++n == 2) print $2 }' /proc/net/snmp; }
switches() { awk '/^ctxt/ { print $2 }' /proc/stat; }
PERF_OUT="${TMPDIR:-/tmp}/launch_traffic.$$.perf"
trap 'rm -f "$PERF_OUT"' EXIT
PERF=(); perf stat -e raw_syscalls:sys_enter -a -x, -o /dev/null true 2>/dev/null &&
  PERF=(perf stat -e raw_syscalls:sys_enter -a -x, -o "$PERF_OUT")
syscalls() { if [ ${#PERF[@]} -gt 0 ]; then awk -F, '/raw_syscalls/ { print $1 }' "$PERF_OUT"; else echo 0; fi; }
printf "%-8s %16s %18s %14s %12s\n" vendor datagrams/tick ctx_switches/tick syscalls/tick ticks/s
d=20
for v in "${VENDORS[@]}"; do
  rows=()
  for sim in "$T" "$((3 * T))"; do
    d=$(( d % 24 + 1 ))  # domains up to 24: their fixed ports stay below the ephemeral range
    g0=$(datagrams); c0=$(switches)
    ticks=$("${PERF[@]}" build/bin/swarm launch scenarios/ch5-set1.yaml --vendor "$v" --mode lockstep --duration "$sim" \
              --domain $d --json | python3 -c 'import json,sys; r=json.loads(sys.stdin.read()); print(r["ticks"], r["ticks_per_s"])')
    rows+=("$ticks $(( $(datagrams) - g0 )) $(( $(switches) - c0 )) $(syscalls)")
  done
  python3 -c '
import sys
(t1, r1, g1, c1, s1), (t2, r2, g2, c2, s2) = [list(map(float, row.split())) for row in sys.argv[2:4]]
calls = "%14.1f" % ((s2 - s1) / (t2 - t1)) if s2 > 0 else "%14s" % "-"
print("%-8s %16.1f %18.1f %s %12.0f" % (sys.argv[1], (g2 - g1) / (t2 - t1), (c2 - c1) / (t2 - t1), calls, r2))' "$v" "${rows[@]}"
done
