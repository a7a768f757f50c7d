#!/usr/bin/env bash
# Instructions and cache misses per robot-tick of the in-process engine at the ch. 6 density (the
# scaling check of issue 2), counted by valgrind's cachegrind: unlike wall time on a shared VM,
# the counts do not depend on the neighbours. Each size runs twice (T and 2T simulated seconds);
# the difference divided by the extra robot-ticks is the marginal cost of a tick, free of set-up.
# The last-level cache is simulated at LL_MB megabytes, so the misses say whether a swarm's
# per-tick working set fits a cache of that size: where it does not, wall time per robot-tick
# rises although the instructions do not.
#
#   bench/instructions.sh [ROBOTS...]        (default: 1000 5000; needs valgrind)
#
# Environment: SWARM (the swarm binary, default build/bin/swarm), SECONDS_T (default 10),
# LL_MB (simulated last-level cache, default 16; 16-way, 64-byte lines), COLLISION_RULE (cone,
# the rule the ch. 6 scenarios are pinned to, default; or proximity, the ch. 5 code's ring).
set -euo pipefail
cd "$(dirname "$0")/.."
SWARM="${SWARM:-build/bin/swarm}"
T="${SECONDS_T:-10}"
LL_MB="${LL_MB:-16}"
sizes=("$@")
[ ${#sizes[@]} -eq 0 ] && sizes=(1000 5000)
command -v valgrind >/dev/null || { echo "needs valgrind: apt-get install valgrind" >&2; exit 2; }
[ -x "$SWARM" ] || { echo "no $SWARM: run ./setup first" >&2; exit 2; }
case "${COLLISION_RULE:-cone}" in
  cone) ROBOT_RULES="collision_rule: cone, search_steps: on_arrival, informed_trip_patience: 0" ;;
  proximity) ROBOT_RULES="collision_rule: proximity" ;;
  *) echo "COLLISION_RULE must be cone or proximity" >&2; exit 2 ;;
esac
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
robots: {count: $1, $ROBOT_RULES}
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

# ROBOTS SECONDS -> "instructions D1-misses LL-misses" (data accesses, reads and writes)
count() {
  scenario "$1" "$2" "$tmp/s.yaml"
  valgrind --tool=cachegrind --cache-sim=yes --LL=$((LL_MB * 1048576)),16,64 \
    --cachegrind-out-file="$tmp/cg" "$SWARM" run "$tmp/s.yaml" --json --quiet >/dev/null 2>"$tmp/vg" ||
    { cat "$tmp/vg" >&2; exit 1; }
  awk '/^summary:/ { print $2, $6 + $9, $7 + $10 }' "$tmp/cg"
}

printf "LL simulated: %d MB. Per robot-tick, the marginal cost of a tick (%ds to %ds):\n" "$LL_MB" "$T" $((2 * T))
printf "%8s %14s %12s %12s\n" robots instructions "D1 misses" "LL misses"
first=""
for n in "${sizes[@]}"; do
  read -r ia da la < <(count "$n" "$T")
  read -r ib db lb < <(count "$n" $((2 * T)))
  per=$(awk -v a="$ia" -v b="$ib" -v n="$n" -v t="$T" 'BEGIN { printf "%.0f", (b - a) / (n * t * 32) }')
  d1=$(awk -v a="$da" -v b="$db" -v n="$n" -v t="$T" 'BEGIN { printf "%.1f", (b - a) / (n * t * 32) }')
  ll=$(awk -v a="$la" -v b="$lb" -v n="$n" -v t="$T" 'BEGIN { printf "%.2f", (b - a) / (n * t * 32) }')
  printf "%8d %14d %12s %12s\n" "$n" "$per" "$d1" "$ll"
  [ -z "$first" ] && first=$per
done
echo "ratio of the last to the first size's instructions per robot-tick: $(awk -v a="$first" -v b="$per" 'BEGIN { printf "%.3f", b / a }') (1 = linear)"
