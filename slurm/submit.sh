#!/usr/bin/env bash
# A swarm experiment on a Slurm cluster: an array of SHARDS tasks, one shard each, and the merge
# as a job that waits for them all. OUT must be on a file system every node sees.
# usage: slurm/submit.sh NAME SHARDS OUT [swarm experiment flags: --replicates, --series, ...]
#   (relative paths in the flags, as --scenarios, are taken from where you submit)
#   SWARM=/path/to/swarm (default: this checkout's build/bin/swarm); SBATCH_FLAGS: more sbatch
#   flags for every job (e.g. "--partition=long --cpus-per-task=4").
# Prints the array's and the merge's job ids.
set -euo pipefail
[ $# -ge 3 ] || { sed -n '2,8p' "$0"; exit 2; }
name="$1"; shards="$2"; out="$(realpath -m "$3")"; shift 3
here="$(cd "$(dirname "$0")" && pwd)"
swarm="$(realpath "${SWARM:-$here/../build/bin/swarm}")"
[ -x "$swarm" ] || { echo "submit.sh: no swarm binary at $swarm (build it, or set SWARM)" >&2; exit 2; }
mkdir -p "$out"
# --resume belongs to the shards only; the merge takes replicates and seed from them.
merge_flags=()
for f in "$@"; do [ "$f" = "--resume" ] || merge_flags+=("$f"); done
# shellcheck disable=SC2086
array=$(sbatch --parsable ${SBATCH_FLAGS:-} --array="1-$shards" --output="$out/slurm-shard-%a.out" \
  --export="ALL,SWARM=$swarm" "$here/experiment.sbatch" "$name" "$out" "$@")
# shellcheck disable=SC2086
merge=$(sbatch --parsable ${SBATCH_FLAGS:-} --dependency="afterok:$array" --output="$out/slurm-merge.out" \
  --export="ALL,SWARM=$swarm" "$here/merge.sbatch" "$name" "$out" "${merge_flags[@]}")
echo "array $array ($shards shards into $out/shard-K), merge $merge (into $out/merged)"
