#!/usr/bin/env bash
# What DDS Security costs, each figure without and then with --secure, side by side:
#   1. lock-step ch5-set1 (24 robots, 4 depots, the world), each vendor mix: ticks/s, CPU per
#      tick, discovery (bench/launch_bench.sh);
#   2. real time at 32 Hz with ROBOTS robots (default 100), each vendor: late commands, world
#      overruns, discovery (bench/realtime_scale.sh).
# Usage: bench/secure_cost.sh [SECONDS] [ROBOTS]       (about 30 minutes on 2 cores)
# Environment: PAUSE_DAMON=1 as for realtime_scale.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
SECONDS_LOCKSTEP="${1:-30}"; ROBOTS="${2:-100}"
echo "## lock-step, ch5-set1, ${SECONDS_LOCKSTEP} s"
SECURE_AB=1 bench/launch_bench.sh "$SECONDS_LOCKSTEP" 1
echo "## real time, ${ROBOTS} robots, 30 s"
for v in cyclone mixed fast; do SECURE_AB=1 bench/realtime_scale.sh "$v" "$ROBOTS"; done
