#!/usr/bin/env bash
# The event-log fingerprints of a build: 12 shipped scenarios in-process (120 simulated seconds
# each, their own seeds) and ch5-small as lock-step processes over each vendor mix (equal to its in-process line). A change that
# must not alter behaviour (a refactoring of the process contract, a format pass) leaves every
# line the same: run it before and after and diff the two outputs.
#   bench/event_logs.sh [BUILD_DIR] > fingerprints.txt     (about 2 minutes on 2 cores)
set -euo pipefail
cd "$(dirname "$0")/.."
bin="${1:-build}/bin/swarm"
[[ -x "$bin" ]] || { echo "event_logs.sh: no $bin (build first)" >&2; exit 2; }
scenarios=(ch3-cpfa ch3-mpfa-8nests ch4-scalability-r16 ch4-adaptation-t512 ch5-set1 ch5-small
           ch6-set1-r16 ch6-set2-r16 ch6-set3-r16 ch6-small ch7-config1 ch7-config2)
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for s in "${scenarios[@]}"; do
  "$bin" run "scenarios/$s.yaml" --duration 120 --out "$out/$s" > /dev/null
  sha=$(tail -n 1 "$out/$s/runs.csv" | awk -F, '{print $(NF-2)}')
  echo "run    $s $sha"
done
for vendor in cyclone fast mixed; do
  sha=$(timeout 300 "$bin" launch scenarios/ch5-small.yaml --vendor "$vendor" --duration 120 |
        sed -n 's/.*sha256 \([0-9a-f]*\).*/\1/p')
  echo "launch ch5-small/$vendor $sha"
done
