# A chapter 6 transport network small enough for tests: Set I's 4 regions of 2 x 2 m in a
# 4 x 4 m arena, 2 searching robots per region, one delivery depot per zone, 90 seconds.
name: ch6-small
description: "ch. 6 Set I variant for tests: N_r = 4, 8 robots, 4 delivery depots"
algorithm: mpfa_t
seed: 1
arena: {width_m: 4, height_m: 4}
# The ch. 6 code's avoidance (Transportation_MPFA/source/Base/BaseController.cpp @e71babf): the
# proximity rule with an 80-deg cone and U(0.5, 1) s of forward turns.
robots: {count: 8, avoidance_cone_deg: 80, avoidance_delay_min_s: 0.5, avoidance_delay_max_s: 1.0}
# NestRadius 0.19 in that code's XMLs of this size; zones above the leaves grow by sqrt(1 + levels above the leaves).
depots: {radius_m: 0.19}
resources:
  distribution: random
  count: 16
  radius_m: 0.05
  replenish: true
transport:
  zone_radius_by_level: true
  regions: 4
  base_capacity: 4
  depot_speed_mps: 0.16
  lane_offset_m: 0.12
# Hundreds of depots converge on the zones: push overlaps apart until none remain (up to 8 passes).
physics: {contact_passes: 8}
stop: {duration_s: 90}
timing: {tick_rate_hz: 32, probability_check_period_s: 5.0}
