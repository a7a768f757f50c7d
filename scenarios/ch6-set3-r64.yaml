# Chapter 6, Table 6.2 Set III: 64 region(s) of 5 x 5 m in a 40 x 40 m arena,
# 4 searching robots per region, 1600 resources at density 1 per m^2 replenished on pickup,
# delivery depots at 0.16 m/s with capacity x 8 per level towards the centre (4, 32, 256, 2048); 30 minutes.
# Run with --algorithm mpfa_explosion (the MPFA) or mpfa_t (MPFA_T), and --ideal-transport
# for MPFA* / MPFA_T* (depots pass through everything). Depot counts follow Table 6.2.
name: ch6-set3-r64
description: "ch. 6 Set III, N_r = 64, A = 40 x 40 m"
algorithm: mpfa_t
seed: 1
arena: {width_m: 40, height_m: 40}
# Pinned to the rules these figures were measured with (docs/model.md): the ch. 6 code's rule (proximity, cone 80 deg, delay 0.5-1 s) is not rerun yet.
robots: {count: 256, collision_rule: cone, search_steps: on_arrival, informed_trip_patience: 0}
depots: {radius_m: 0.15}
resources:
  distribution: random
  count: 1600
  radius_m: 0.05
  replenish: true
transport:
  regions: 64
  scale_capacity: true
  base_capacity: 4
  depot_speed_mps: 0.16
  lane_offset_m: 0.12
# Hundreds of depots converge on the zones: push overlaps apart until none remain (up to 8 passes).
physics: {contact_passes: 8}
stop: {duration_s: 1800}
timing: {tick_rate_hz: 32, probability_check_period_s: 5.0}
