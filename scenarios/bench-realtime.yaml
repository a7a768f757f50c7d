# Real-time scaling benchmark: robots spread over a 40 x 40 m arena with 16 collection zones and
# 1 resource per m^2 (replenished), so that the swarm stays as dense as ch. 6's. `--robots N`
# sets the swarm size; bench/realtime_scale.sh sweeps it.
name: bench-realtime
algorithm: mpfa_static
arena: {width_m: 40, height_m: 40}
# The rules the real-time figures in README.md and docs/distributed.md were measured with (the
# proximity rule adds 24 readings, 192 bytes, to every Sense).
robots: {count: 100, collision_rule: cone, search_steps: on_arrival, informed_trip_patience: 0,
         density_count: around_resource, informed_turn: eq_5_2}
depots: {count: 16, radius_m: 0.25, placement: uniform}
resources: {distribution: random, count: 1600, radius_m: 0.05, replenish: true}
stop: {duration_s: 30}
timing: {tick_rate_hz: 32, probability_check_period_s: 5.0, controller_clock_start: 0}
