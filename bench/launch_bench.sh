#!/usr/bin/env bash
# Lock-step ticks per second of ch. 5 set 1 as processes (24 robots + 4 depots + the world) for
# each vendor mix, with discovery time and memory per process. Usage: bench/launch_bench.sh
# [SIM_SECONDS]   (run from the repository; needs ./setup)
set -euo pipefail
cd "$(dirname "$0")/.."
SECONDS_SIM="${1:-60}"
printf "%-8s %9s %12s %12s %14s %12s  %s\n" vendor ticks/s discovery_s world_MiB body_MiB_med body_MiB_max sha256
d=30
for v in cyclone fast mixed; do
  d=$((d + 1))
  build/bin/swarm launch scenarios/ch5-set1.yaml --vendor "$v" --mode lockstep --duration "$SECONDS_SIM" \
      --domain $d --json | python3 -c '
import json, sys
r = json.loads(sys.stdin.read()); m = r["memory_mib"]
print("%-8s %9.0f %12.2f %12.1f %14.1f %12.1f  %s" % (sys.argv[1], r["ticks_per_s"], r["discovery_s"],
      m["world"], m["body_median"], m["body_max"], r["event_log_sha256"][:16]))' "$v"
done
echo "in-process: $(build/bin/swarm run scenarios/ch5-set1.yaml --duration "$SECONDS_SIM" --json --quiet |
  python3 -c 'import json,sys; print(json.loads(sys.stdin.read())["event_log_sha256"][:16])')"
