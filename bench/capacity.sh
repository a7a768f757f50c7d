#!/usr/bin/env bash
# What this machine allows against what the swarm gets (issue 31), in one run:
#   - the floor: udp_floor, one world and 28 body processes exchanging one datagram each way per
#     tick over plain loopback UDP (no DDS, no logic);
#   - Cyclone's own ping-pong (ddsperf, loopback only): one DDS round trip;
#   - lock-step ch. 5 set 1 as processes (24 robots + 4 depots + the world) for each vendor mix,
#     as ticks per second and as a share of the floor.
# Real-time capacity (robots held at 32 Hz) and discovery take minutes per size:
# REALTIME="cyclone:200 mixed:150" adds bench/realtime_scale.sh for each VENDOR:ROBOTS given (its
# PAUSE_DAMON and AB pass through).
#   bench/capacity.sh [SECONDS]   floor and ping-pong for SECONDS (20), launches of 60 simulated s
#                                 (run from the repository after a build; about 2 minutes)
set -euo pipefail
cd "$(dirname "$0")/.."
secs="${1:-20}"
floor=$(build/bin/udp_floor 28 "$secs" | python3 -c 'import json,sys; print(json.load(sys.stdin)["ticks_per_s"])')
printf "%-34s %10s ticks/s\n" "floor: UDP fan-out/fan-in, 28" "$floor"
# ddsperf on loopback only: its own participants, a config that names no other interface.
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
cat > "$tmp/cyclone.xml" <<'XML'
<CycloneDDS><Domain><General><Interfaces><NetworkInterface address="127.0.0.1"/></Interfaces>
<AllowMulticast>false</AllowMulticast></General>
<Discovery><Peers><Peer address="127.0.0.1"/></Peers><ParticipantIndex>auto</ParticipantIndex></Discovery>
</Domain></CycloneDDS>
XML
if command -v ddsperf > /dev/null; then
  export CYCLONEDDS_URI="file://$tmp/cyclone.xml"
  timeout $((secs + 10)) ddsperf -D "$secs" -i 23 pong > "$tmp/pong" 2>&1 & pong=$!
  sleep 1
  timeout $((secs + 10)) ddsperf -D "$secs" -i 23 ping > "$tmp/ping" 2>&1 || true
  kill "$pong" 2> /dev/null || true; wait "$pong" 2> /dev/null || true
  unset CYCLONEDDS_URI
  rt=$(grep -o 'mean [0-9.]*us min [0-9.]*us 50% [0-9.]*us 90% [0-9.]*us 99% [0-9.]*us' "$tmp/ping" | tail -1)
  printf "%-34s %s\n" "ddsperf ping-pong (Cyclone)" "${rt:-no result}"
else
  echo "ddsperf: not installed (Debian cyclonedds-tools)"
fi
d=0
for v in cyclone fast mixed; do
  d=$((d % 24 + 1))  # domains up to 24: their fixed ports stay below the ephemeral range
  out=$(build/bin/swarm launch scenarios/ch5-set1.yaml --vendor "$v" --mode lockstep \
          --duration 60 --domain $d --json 2> /dev/null) || { echo "$v: launch failed"; continue; }
  python3 -c '
import json, sys
r = json.loads(sys.argv[2]); floor = float(sys.argv[3])
target = 1500 if sys.argv[1] == "cyclone" else 1000  # issue 31: the goal on 2 cores
print("%-34s %10.1f ticks/s  %4.0f%% of the floor, target %d (%.0f%% of the floor)" % (
      "lock-step ch5-set1, " + sys.argv[1], r["ticks_per_s"], 100 * r["ticks_per_s"] / floor, target,
      100 * target / floor))' "$v" "$out" "$floor"
done
# Real time and discovery, against the targets: hold 32 Hz (late commands and overruns under 1%)
# with 400 robots over Cyclone, 300 mixed, 200 over Fast DDS; discover 200 robots within 30 s over
# Cyclone and 60 s mixed and over Fast DDS (--discovery server: AB='--discovery server'), 400
# over Cyclone within 60 s.
for spec in ${REALTIME:-}; do
  bench/realtime_scale.sh "${spec%%:*}" "${spec##*:}" | tail -n +2
done
