# A chapter 6 transport network small enough for tests: Set I's 4 regions of 2 x 2 m in a
# 4 x 4 m arena, 2 searching robots per region, one delivery depot per zone, 90 seconds.
name: ch6-small
description: "ch. 6 Set I variant for tests: N_r = 4, 8 robots, 4 delivery depots"
algorithm: mpfa_t
seed: 1
arena: {width_m: 4, height_m: 4}
# Pinned to the rules these figures were measured with (docs/model.md): the ch. 6 code's rule (proximity, cone 80 deg, delay 0.5-1 s) is not rerun yet.
robots: {count: 8, collision_rule: cone, search_steps: on_arrival, informed_trip_patience: 0}
depots: {radius_m: 0.15}
resources:
  distribution: random
  count: 16
  radius_m: 0.05
  replenish: true
transport:
  regions: 4
  base_capacity: 4
  depot_speed_mps: 0.16
  lane_offset_m: 0.12
# Hundreds of depots converge on the zones: push overlaps apart until none remain (up to 8 passes).
physics: {contact_passes: 8}
stop: {duration_s: 90}
timing: {tick_rate_hz: 32, probability_check_period_s: 5.0}
