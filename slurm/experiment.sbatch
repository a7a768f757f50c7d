#!/bin/bash
# One shard of a swarm experiment per array task: task K of N runs `swarm experiment NAME
# --shard K/N` into OUT/shard-K (--resume: a requeued task keeps the runs it had finished).
# Submit with slurm/submit.sh, which also queues the merge; by hand:
#   sbatch --array=1-N --export=ALL,SWARM=/path/to/swarm slurm/experiment.sbatch NAME OUT [FLAGS]
#SBATCH --job-name=swarm-shard
#SBATCH --output=swarm-shard-%A_%a.out
set -euo pipefail
name="$1"; out="$2"; shift 2
k="${SLURM_ARRAY_TASK_ID:?run as an array job: sbatch --array=1-N}"
n="${SLURM_ARRAY_TASK_COUNT:?run as an array job: sbatch --array=1-N}"
exec "${SWARM:-swarm}" experiment "$name" --shard "$k/$n" --out "$out/shard-$k" --resume --quiet \
  --threads "${SLURM_CPUS_PER_TASK:-1}" "$@"
