#!/usr/bin/env bash
# Instructions per robot-tick of the in-process engine at the ch. 6 density (the scaling check of
# issue 2), counted by valgrind's callgrind: unlike wall time on a shared VM, the count does not
# depend on the neighbours. Each size runs twice (T and 2T simulated seconds); the difference
# divided by the extra robot-ticks is the marginal cost of a tick, free of set-up.
#
#   bench/instructions.sh [ROBOTS...]        (default: 1000 5000; needs valgrind)
#
# Environment: SWARM (the swarm binary, default build/bin/swarm), SECONDS_T (default 10).
set -euo pipefail
cd "$(dirname "$0")/.."
SWARM="${SWARM:-build/bin/swarm}"
T="${SECONDS_T:-10}"
sizes=("$@")
[ ${#sizes[@]} -eq 0 ] && sizes=(1000 5000)
command -v valgrind >/dev/null || { echo "needs valgrind: apt-get install valgrind" >&2; exit 2; }
[ -x "$SWARM" ] || { echo "no $SWARM: run ./setup first" >&2; exit 2; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# The ch. 6 density: regions of 5 x 5 m, 4 robots and a zone each, 1 resource per m^2 kept by
# replenishment (as bench/engine_bench.cpp's BM_Ch6Density).
scenario() {  # ROBOTS SECONDS FILE
  local side
  side=$(awk -v n="$1" 'BEGIN { printf "%.6f", sqrt(25 * int(n / 4)) }')
  cat >"$3" <<EOF
name: density-$1
algorithm: mpfa_static
seed: 1
arena: {width_m: $side, height_m: $side}
robots: {count: $1}
depots: {count: $(($1 / 4)), radius_m: 0.25, placement: uniform}
resources:
  distribution: random
  count: $(awk -v s="$side" 'BEGIN { printf "%d", s * s }')
  radius_m: 0.05
  replenish: true
stop: {duration_s: $2}
timing: {tick_rate_hz: 32, probability_check_period_s: 5.0}
EOF
}

count() {  # ROBOTS SECONDS -> instructions
  scenario "$1" "$2" "$tmp/s.yaml"
  valgrind --tool=callgrind --callgrind-out-file="$tmp/cg" "$SWARM" run "$tmp/s.yaml" --json --quiet \
    >/dev/null 2>"$tmp/vg" || { cat "$tmp/vg" >&2; exit 1; }
  sed -n 's/.*Collected : \([0-9]*\).*/\1/p' "$tmp/vg"
}

printf "%8s %16s %16s %14s\n" robots "instr ${T}s" "instr $((2 * T))s" "per robot-tick"
first=""
for n in "${sizes[@]}"; do
  a=$(count "$n" "$T")
  b=$(count "$n" $((2 * T)))
  per=$(awk -v a="$a" -v b="$b" -v n="$n" -v t="$T" 'BEGIN { printf "%.0f", (b - a) / (n * t * 32) }')
  printf "%8d %16d %16d %14d\n" "$n" "$a" "$b" "$per"
  [ -z "$first" ] && first=$per
done
echo "ratio of the last to the first size's cost per robot-tick: $(awk -v a="$first" -v b="$per" 'BEGIN { printf "%.3f", b / a }') (1 = linear)"
