#!/usr/bin/env bash
# ch. 6 scaling (Table 6.2): resources collected at the centre in 30 minutes against arena area,
# and the log-log slope (the scaling exponent of Fig. 6.3), per algorithm. Long: Set III with
# 30 replicates is hours on 2 cores. Usage:
#   bench/ch6_scaling.sh [SET] [REPLICATES] [THREADS]      e.g. bench/ch6_scaling.sh 3 30 2
# Writes every run to build/ch6-set$SET.jsonl and prints medians and slopes.
set -euo pipefail
cd "$(dirname "$0")/.."
SET="${1:-3}"; REPS="${2:-10}"; THREADS="${3:-2}"
OUT="build/ch6-set$SET.jsonl"
: > "$OUT"
for f in $(ls scenarios/ch6-set"$SET"-r*.yaml | sort -t r -k 3 -n); do
  for alg in "mpfa_explosion" "mpfa_t" "mpfa_explosion --ideal-transport" "mpfa_t --ideal-transport"; do
    echo "ch6_scaling: $f $alg ($REPS replicates)" >&2
    # shellcheck disable=SC2086
    build/bin/swarm run "$f" --algorithm $alg --replicates "$REPS" --threads "$THREADS" --json --quiet |
      python3 -c '
import json, sys
tag = sys.argv[1]
for line in sys.stdin:
    r = json.loads(line); r["variant"] = tag; print(json.dumps(r))' "$alg" >> "$OUT"
  done
done
python3 - "$OUT" <<'PY'
import json, math, statistics, sys
from collections import defaultdict
runs = [json.loads(l) for l in open(sys.argv[1])]
by = defaultdict(lambda: defaultdict(list))
for r in runs:
    by[r["variant"]][r["scenario"]].append(r["resources_collected"])
names = {"mpfa_explosion": "MPFA", "mpfa_t": "MPFA_T", "mpfa_explosion --ideal-transport": "MPFA*",
         "mpfa_t --ideal-transport": "MPFA_T*"}
print("%-9s %-16s %8s %10s %10s" % ("variant", "scenario", "runs", "median", "lost+dup"))
for v, per in by.items():
    xs, ys = [], []
    for scen, vals in sorted(per.items(), key=lambda kv: int(kv[0].split("-r")[1])):
        rs = [r for r in runs if r["variant"] == v and r["scenario"] == scen]
        a = rs[0]["arena_m2"]
        bad = sum(r["resources_lost"] + r["resources_duplicated"] for r in rs)
        print("%-9s %-16s %8d %10.1f %10d" % (names[v], scen, len(vals), statistics.median(vals), bad))
        for y in vals:
            if y > 0:
                xs.append(math.log2(a)); ys.append(math.log2(y))
    n = len(xs)
    if n >= 2 and len(set(xs)) >= 2:
        mx, my = sum(xs) / n, sum(ys) / n
        slope = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sum((x - mx) ** 2 for x in xs)
        print("%-9s log-log slope of collected vs area: %.2f (over %d runs)" % (names[v], slope, n))
PY
