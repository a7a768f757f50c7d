# Chapter 6, Table 6.2 Set II: 16 region(s) of 2 x 2 m in a 8 x 8 m arena,
# 4 searching robots per region, 64 resources at density 1 per m^2 replenished on pickup,
# delivery depots at 0.32 m/s with capacity 4; 30 minutes.
# Run with --algorithm mpfa_explosion (the MPFA) or mpfa_t (MPFA_T), and --ideal-transport
# for MPFA* / MPFA_T* (depots pass through everything). Depot counts follow Table 6.2.
name: ch6-set2-r16
description: "ch. 6 Set II, N_r = 16, A = 8 x 8 m"
algorithm: mpfa_t
seed: 1
arena: {width_m: 8, height_m: 8}
# Pinned to the rules these figures were measured with (docs/model.md): the ch. 6 code's rule (proximity, cone 80 deg, delay 0.5-1 s) is not rerun yet.
robots: {count: 64, collision_rule: cone, search_steps: on_arrival, informed_trip_patience: 0}
depots: {radius_m: 0.15}
resources:
  distribution: random
  count: 64
  radius_m: 0.05
  replenish: true
transport:
  regions: 16
  scale_capacity: false
  base_capacity: 4
  depot_speed_mps: 0.32
  lane_offset_m: 0.12
# Hundreds of depots converge on the zones: push overlaps apart until none remain (up to 8 passes).
physics: {contact_passes: 8}
stop: {duration_s: 1800}
timing: {tick_rate_hz: 32, probability_check_period_s: 5.0}
