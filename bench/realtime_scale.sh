#!/usr/bin/env bash
# Real-time scaling: robot processes (plus 16 depots and the world) at 32 Hz on this machine;
# a size holds when world overruns and late commands stay under 1%; deaths are bodies the world
# took for dead (none is killed here), lapses the lapsed leases of bodies heard again. Usage:
#   bench/realtime_scale.sh [VENDOR] [SIZES...]      e.g. bench/realtime_scale.sh cyclone 25 50 75
# Environment: PAUSE_DAMON=1 (root) switches the kernel's DAMON monitors off for the sweep and
# back on at the end: a physical-address monitor sampling every 500 ms stalls every process of a
# large swarm at once (docs/distributed.md). The first line says whether one was running.
# Discovery may take up to 600 s (Fast DDS, 200 robots: 335-405 s). SECURE_AB=1: each size runs
# without and then with --secure (DDS Security), side by side ("+sec" after the vendor);
# AB='FLAGS' the same with any launch flags (AB='--discovery server': "+ab" after the vendor).
set -euo pipefail
cd "$(dirname "$0")/.."
VENDOR="${1:-cyclone}"; shift || true
SIZES=("$@"); [ ${#SIZES[@]} -gt 0 ] || SIZES=(25 50 75 100)
damon=(); for f in /sys/kernel/mm/damon/admin/kdamonds/*/state; do [ -r "$f" ] && [ "$(cat "$f")" = on ] && damon+=("$f"); done
if [ ${#damon[@]} -gt 0 ] && [ "${PAUSE_DAMON:-0}" = 1 ]; then
  trap 'for f in "${damon[@]}"; do echo on > "$f"; done' EXIT
  for f in "${damon[@]}"; do echo off > "$f"; done
  echo "# DAMON: ${#damon[@]} monitor(s) paused for this sweep (restored at exit)"
elif [ ${#damon[@]} -gt 0 ]; then
  echo "# DAMON: ${#damon[@]} monitor(s) running: their sampling stalls large swarms (PAUSE_DAMON=1 to pause)"
else
  echo "# DAMON: no monitor running"
fi
printf "%-8s %7s %10s %10s %10s %10s %12s %10s %16s %7s %7s\n" vendor robots processes ticks/s overrun% late% discovery_s \
  MiB_total cmd_p50/p99_ms deaths lapses
d=0
variants=(""); [ "${SECURE_AB:-0}" = 1 ] && variants=("" --secure)
tag=sec; [ -n "${AB:-}" ] && { variants=("" "$AB"); tag=ab; }
for n in "${SIZES[@]}"; do
 for secure in "${variants[@]}"; do
  d=$(( d % 24 + 1 ))  # domains up to 24: their fixed ports stay below the ephemeral range
  label="$VENDOR${secure:++$tag}"
  # shellcheck disable=SC2086
  err=$(mktemp)  # warnings (a large Fast DDS-only swarm gets one) stay out of the JSON
  out=$(build/bin/swarm launch scenarios/bench-realtime.yaml --robots "$n" --vendor "$VENDOR" --mode realtime \
          --duration 30 --ready-timeout 600 --domain $d --json $secure 2>"$err") ||
    { echo "$label $n: failed: $(head -c 300 "$err")"; rm -f "$err"; continue; }
  rm -f "$err"
  python3 -c '
import json, sys
r = json.loads(sys.argv[3]); ticks = r["ticks"]; bodies = r["processes"] - 1; c = r["timing_ms"]["command_delay"]
print("%-8s %7s %10d %10.1f %10.2f %10.2f %12.1f %10.0f %16s %7d %7d" % (sys.argv[1], sys.argv[2], r["processes"],
      r["ticks_per_s"], 100.0 * r["world_overruns"] / ticks, 100.0 * r["late_commands"] / (ticks * bodies),
      r["discovery_s"], r["memory_mib"]["total"], "%g/%g" % (c["p50"], c["p99"]), r["deaths"],
      r["lapses_survived"]))' "$label" "$n" "$out"
 done
done
