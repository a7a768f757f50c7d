#!/usr/bin/env bash
# The GA on a Slurm cluster: ISLANDS independent GAs as an array (slurm/evolve.sbatch says why
# islands), then a job that re-scores each island's best on common placements and keeps the
# winner as OUT/best.yaml. OUT must be on a file system every node sees.
# usage: slurm/submit_evolve.sh SCENARIO ISLANDS OUT [SEED] [-- swarm evolve flags]
#   SWARM=/path/to/swarm (default: this checkout's build/bin/swarm); SBATCH_FLAGS: more sbatch
#   flags for every job. PICK_PLACEMENTS: placements of the re-scoring (10).
set -euo pipefail
[ $# -ge 3 ] || { sed -n '2,8p' "$0"; exit 2; }
scenario="$(realpath "$1")"; islands="$2"; out="$(realpath -m "$3")"; shift 3
seed=1
if [ $# -gt 0 ] && [ "$1" != "--" ]; then seed="$1"; shift; fi
[ "${1:-}" = "--" ] && shift
here="$(cd "$(dirname "$0")" && pwd)"
swarm="$(realpath "${SWARM:-$here/../build/bin/swarm}")"
[ -x "$swarm" ] || { echo "submit_evolve.sh: no swarm binary at $swarm (build it, or set SWARM)" >&2; exit 2; }
mkdir -p "$out"
# shellcheck disable=SC2086
array=$(sbatch --parsable ${SBATCH_FLAGS:-} --array="1-$islands" --output="$out/slurm-island-%a.out" \
  --export="ALL,SWARM=$swarm" "$here/evolve.sbatch" "$scenario" "$out" "$seed" "$@")
# shellcheck disable=SC2086
pick=$(sbatch --parsable ${SBATCH_FLAGS:-} --dependency="afterok:$array" --output="$out/slurm-pick.out" \
  --export="ALL,SWARM=$swarm" "$here/evolve_pick.sbatch" "$out" "${PICK_PLACEMENTS:-10}")
echo "array $array ($islands islands into $out/island-K), pick $pick (into $out/best.yaml)"
