#!/usr/bin/env bash
# plots/count_events.py counts what a run's events.log says: its median deliveries equal the
# median resources_collected of the same runs (runs.csv), its pickups their resources_picked_up
# (the chapter 3-4 code's count, which the world keeps), and pickups are at least as many.
# usage: count_events_test.sh SWARM SRC OUT
set -u
SWARM="$1"; SRC="$2"; OUT="$3"
rm -rf "$OUT"; mkdir -p "$OUT"
"$SWARM" run "$SRC/scenarios/ch4-scalability-r64.yaml" --algorithm cpfa --seed 1 --replicates 3 \
  --duration 60 --out "$OUT/runs" > /dev/null || { echo "FAIL: swarm run"; exit 1; }
line=$(python3 "$SRC/plots/count_events.py" "$OUT/runs" | tail -1) || { echo "FAIL: count_events"; exit 1; }
IFS=, read -r _ runs picked delivered _ _ <<< "$line"
median_of() {
  python3 -c 'import csv, statistics, sys
print("%g" % statistics.median(int(r[sys.argv[2]]) for r in csv.DictReader(open(sys.argv[1]))))' \
    "$OUT/runs/runs.csv" "$1"
}
expected=$(median_of resources_collected)
picked_csv=$(median_of resources_picked_up)
fail=0
[ "$runs" = 3 ] || { echo "FAIL: $runs runs counted, not 3"; fail=1; }
[ "$delivered" = "$expected" ] || { echo "FAIL: delivered $delivered, runs.csv $expected"; fail=1; }
[ "$picked" = "$picked_csv" ] || { echo "FAIL: picked up $picked, runs.csv $picked_csv"; fail=1; }
python3 -c "import sys; sys.exit(not float(sys.argv[1]) >= float(sys.argv[2]) > 0)" "$picked" "$delivered" ||
  { echo "FAIL: picked up $picked against delivered $delivered"; fail=1; }
msg=$(python3 "$SRC/plots/count_events.py" "$OUT" 2>&1) && { echo "FAIL: a folder without runs counted"; fail=1; }
echo "$msg" | grep -q "no \*/events.log" || { echo "FAIL: empty folder: '$msg'"; fail=1; }
[ $fail -eq 0 ] && echo "ok   $runs runs: picked up $picked, delivered $delivered (runs.csv $expected)"
exit $fail
