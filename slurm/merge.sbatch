#!/bin/bash
# The merge of a sharded swarm experiment, queued by slurm/submit.sh after every shard ended
# well (--dependency=afterok): OUT/shard-* into OUT/merged, with its statistics and figures.
#   sbatch --dependency=afterok:JOB --export=ALL,SWARM=/path/to/swarm slurm/merge.sbatch NAME OUT [FLAGS]
#SBATCH --job-name=swarm-merge
#SBATCH --output=swarm-merge-%j.out
set -euo pipefail
name="$1"; out="$2"; shift 2
exec "${SWARM:-swarm}" experiment "$name" --merge "$out"/shard-*/ --out "$out/merged" --quiet "$@"
