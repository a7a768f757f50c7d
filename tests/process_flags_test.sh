#!/usr/bin/env bash
# The flags only a world, robot, depot or rogue process takes are spelled in one place,
# transport/dds/process_args.cpp: the launcher, compose and netns write them through ProcessArgs.
# (--vendor, --domain, --mode, --repair-ms, ... are also flags of `swarm` itself, a different
# program, and are not checked here.)
set -uo pipefail
src="${1:?usage: process_flags_test.sh SOURCE_DIR}"
cd "$src" || exit 2
fail=0
for flag in --scenario --index --result --events --clock-fd --realtime-priority --stall-timeout \
            --counters --log-file --rate; do
  where=$(grep -rln -- "\"$flag\"" agent depot world core transport orchestrator |
          grep -v '^transport/dds/process_args.cpp$')
  if [ -n "$where" ]; then echo "FAIL $flag spelled outside ProcessArgs: $where"; fail=1; fi
done
# Nothing in the launcher reads a process's log: what it needs arrives as records.
if grep -n 'rejected forged=\|swarm-rogue: sent\|"tick " <<\|>> word' orchestrator/launch.cpp; then
  echo "FAIL the launcher parses text out of a process's output"; fail=1
fi
# Robots and depots know nothing of the world's code.
if grep -rn '#include "world/' agent depot; then echo "FAIL agent/ or depot/ includes world/"; fail=1; fi
if grep -n 'swarm_world' agent/CMakeLists.txt depot/CMakeLists.txt; then
  echo "FAIL agent/ or depot/ links the world library"; fail=1
fi
[ "$fail" -eq 0 ] && echo "ok: process flags in one place, no log scraping, no world in the bodies"
exit "$fail"
