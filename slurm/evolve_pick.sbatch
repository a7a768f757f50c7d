#!/bin/bash
# After every island: each island's best.yaml run again on the same fresh placements (seeds
# 900001 on, which no island evolved on), scored as the GA scores (resources collected per
# simulated minute, averaged), so that islands evolved on different placements compare fairly.
# Writes OUT/islands.csv and copies the winner to OUT/best.yaml.
#SBATCH --job-name=swarm-pick
set -euo pipefail
out="$1"; placements="${2:-10}"
swarm="${SWARM:-swarm}"
echo "island,evolved_best,fitness_on_common_placements" > "$out/islands.csv"
best=""; best_fit=-1
for d in "$out"/island-*/; do
  k=$(basename "$d"); k="${k#island-}"
  evolved=$(tail -n 1 "$d/generations.csv" | cut -d, -f2)
  fit=$("$swarm" run "$d/best.yaml" --replicates "$placements" --seed 900001 \
          --threads "${SLURM_CPUS_PER_TASK:-1}" --json --quiet |
        python3 -c 'import json, sys
runs = [json.loads(l) for l in sys.stdin if l.strip()]
print(sum(60 * r["resources_collected"] / r["sim_seconds"] for r in runs) / len(runs))')
  echo "$k,$evolved,$fit" >> "$out/islands.csv"
  if python3 -c "import sys; sys.exit(0 if $fit > $best_fit else 1)"; then best="$d"; best_fit="$fit"; fi
done
[ -n "$best" ] || { echo "evolve_pick: no island folders in $out" >&2; exit 1; }
cp "$best/best.yaml" "$out/best.yaml"
echo "best: $best ($best_fit resources a minute on $placements common placements)"
