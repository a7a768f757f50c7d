#!/usr/bin/env bash
# The news of dead depots (radio.depot_news, docs/faults.md): ch. 5 set 1 (mpfa_static, 24
# robots) in process, run to 88% collected, with 3 of the 4 depots killed at times uniform in
# 20-120 s drawn from each seed; every seed once with the news off and once on (the default).
# Prints one line per run and the medians. About 1 s a run: 60 runs, a minute on one core.
#   bench/depot_news.sh [SEEDS]      e.g. bench/depot_news.sh 30
set -euo pipefail
cd "$(dirname "$0")/.."
SEEDS="${1:-30}"
SWARM=build/bin/swarm
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
ln -s "$PWD/scenarios/params" "$tmp/params"
cp scenarios/ch5-set1.yaml "$tmp/on.yaml"
{ cat scenarios/ch5-set1.yaml; echo "radio: {depot_news: false}"; } > "$tmp/off.yaml"
for s in $(seq 1 "$SEEDS"); do
  faults=$(python3 -c '
import random, sys
r = random.Random(int(sys.argv[1]))
print(" ".join("--fault kill:depot-%d@%.1f" % (d, r.uniform(20, 120)) for d in r.sample(range(4), 3)))' "$s")
  for v in off on; do
    # shellcheck disable=SC2086
    "$SWARM" run "$tmp/$v.yaml" --seed "$s" --quiet --json $faults | python3 -c '
import json, sys
j = json.loads(sys.stdin.read()); c = j["checker"]
print(sys.argv[1], sys.argv[2], j["sim_seconds"], c["max_reroute_s"], c["reroutes"], c["chose_dead"],
      round(c["wasted_trip_s"], 1), c["refusals"], c["repeat_refusals"], c["lost"], c["duplicated"], c["ok"])' "$v" "$s"
  done
done | tee "$tmp/runs.txt"
python3 - "$tmp/runs.txt" <<'PY'
import statistics, sys
rows = [l.split() for l in open(sys.argv[1])]
print("news  t88_s  max_reroute_s  reroutes  chose_dead  wasted_trip_s  (medians)  refusals repeat lost dup (sums)")
for v in ("off", "on"):
    r = [x for x in rows if x[0] == v]
    med = lambda i: statistics.median(float(x[i]) for x in r)
    tot = lambda i: sum(int(x[i]) for x in r)
    print(v, med(2), med(3), med(4), med(5), med(6), tot(7), tot(8), tot(9), tot(10),
          "all ok" if all(x[11] == "True" for x in r) else "NOT OK")
PY
