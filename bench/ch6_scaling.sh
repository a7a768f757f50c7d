#!/usr/bin/env bash
# ch. 6 scaling (Table 6.2): resources collected at the centre in 30 minutes against arena area
# for MPFA, MPFA_T, MPFA* and MPFA_T*, with the log-log slopes (Fig. 6.3). Long: Set III with
# 10 replicates, estimated from per-run times, about 1.5 hours on 2 cores (30: about 5).
# Resumable: runs already in the output folder's runs.csv are kept (swarm experiment --resume),
# so a stopped run continues. Usage:
#   bench/ch6_scaling.sh [SET] [REPLICATES] [THREADS] [swarm experiment flags...]
#   e.g. bench/ch6_scaling.sh 3 10 2
#        bench/ch6_scaling.sh 1 5 2 --traffic-rules --series MPFA,MPFA_T
# Writes build/experiment-ch6-set$SET[-traffic]/ (runs.csv, summary.csv, slopes.csv, loglog.svg,
# report.md).
set -euo pipefail
cd "$(dirname "$0")/.."
SET="${1:-3}"; REPS="${2:-10}"; THREADS="${3:-2}"
EXTRA=("${@:4}")
NAME="ch6-set$SET"
for a in "${EXTRA[@]}"; do [ "$a" = --traffic-rules ] && NAME="$NAME-traffic"; done
exec build/bin/swarm experiment "ch6-set$SET" --replicates "$REPS" --threads "$THREADS" \
  --out "build/experiment-$NAME" --resume "${EXTRA[@]}"
