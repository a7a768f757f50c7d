#!/bin/bash
# One island of the GA per array task: task K runs `swarm evolve` with GA seed SEED + 1000 (K - 1)
# into OUT/island-K. Islands do not migrate: each is an independent GA, so no task waits on
# another (a generation's evaluations, spread over the array, would make every generation wait
# for its slowest task and for the queue), and each island is reproducible from its seed alone.
# Submit with slurm/submit_evolve.sh, which also queues the pick of the best island.
#SBATCH --job-name=swarm-island
set -euo pipefail
scenario="$1"; out="$2"; seed="$3"; shift 3
k="${SLURM_ARRAY_TASK_ID:?run as an array job: sbatch --array=1-N}"
exec "${SWARM:-swarm}" evolve "$scenario" --seed $((seed + 1000 * (k - 1))) --out "$out/island-$k" \
  --threads "${SLURM_CPUS_PER_TASK:-1}" --quiet "$@"
