#!/usr/bin/env bash
# ch. 6 scaling (Table 6.2): resources collected at the centre in 30 minutes against arena area
# for MPFA, MPFA_T, MPFA* and MPFA_T*, with the log-log slopes (Fig. 6.3). Long: Set III with
# 10 replicates took 50 minutes on 2 cores. Usage:
#   bench/ch6_scaling.sh [SET] [REPLICATES] [THREADS]      e.g. bench/ch6_scaling.sh 3 10 2
# Writes build/experiment-ch6-set$SET/ (runs.csv, summary.csv, slopes.csv, loglog.svg, report.md).
set -euo pipefail
cd "$(dirname "$0")/.."
SET="${1:-3}"; REPS="${2:-10}"; THREADS="${3:-2}"
exec build/bin/swarm experiment "ch6-set$SET" --replicates "$REPS" --threads "$THREADS" \
  --out "build/experiment-ch6-set$SET"
