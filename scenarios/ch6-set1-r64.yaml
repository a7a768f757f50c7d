# Chapter 6, Table 6.2 Set I: 64 region(s) of 8 x 8 m in a 64 x 64 m arena,
# 4 searching robots per region, 4096 resources at density 1 per m^2 replenished on pickup,
# delivery depots at 0.16 m/s with capacity 4; 30 minutes.
# Run with --algorithm mpfa_explosion (the MPFA) or mpfa_t (MPFA_T), and --ideal-transport
# for MPFA* / MPFA_T* (depots pass through everything). Depot counts follow Table 6.2.
name: ch6-set1-r64
description: "ch. 6 Set I, N_r = 64, A = 64 x 64 m"
algorithm: mpfa_t
seed: 1
arena: {width_m: 64, height_m: 64}
# The ch. 6 code's avoidance (Transportation_MPFA/source/Base/BaseController.cpp @e71babf): the
# proximity rule with an 80-deg cone and U(0.5, 1) s of forward turns.
robots: {count: 256, avoidance_cone_deg: 80, avoidance_delay_min_s: 0.5, avoidance_delay_max_s: 1.0}
# NestRadius 0.20 in that code's XMLs of this size; zones above the leaves grow by sqrt(1 + levels above the leaves).
depots: {radius_m: 0.20}
resources:
  distribution: random
  count: 4096
  radius_m: 0.05
  replenish: true
transport:
  zone_radius_by_level: true
  regions: 64
  scale_capacity: false
  base_capacity: 4
  depot_speed_mps: 0.16
  lane_offset_m: 0.12
# Hundreds of depots converge on the zones: push overlaps apart until none remain (up to 8 passes).
physics: {contact_passes: 8}
stop: {duration_s: 1800}
timing: {tick_rate_hz: 32, probability_check_period_s: 5.0}
