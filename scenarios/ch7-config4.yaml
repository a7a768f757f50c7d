# Chapter 7, Table 7.1 configuration 4: four 4 x 8 piles in the corners, 7.43 m from the zone: 4 robots, 14 x 14 m,
# 128 cubes, 20 minutes. Run with --algorithm ddsa or cpfa.
name: ch7-config4
description: "ch. 7 configuration 4: four 4 x 8 piles in the corners, 7.43 m from the zone"
algorithm: ddsa
seed: 1
arena: {width_m: 14, height_m: 14}
# Pinned to the rules these figures were measured with (docs/model.md): ch. 7 ran in Gazebo, not ARGoS: no research code to follow.
robots: {count: 4, collision_rule: cone, search_steps: on_arrival, informed_trip_patience: 0,
         density_count: around_resource, informed_turn: eq_5_2}
# One central collection zone (the CPFA and the DDSA both use the central nest).
depots: {count: 1, radius_m: 0.5}
stop: {duration_s: 1200}
timing: {tick_rate_hz: 32, probability_check_period_s: 0.5, controller_clock_start: 0}
# g: neighbouring spiral paths this far apart. The Swarmies' 0.41 m matched their camera;
# here a path sweeps 2 x pickup radius (0.26 m), so g = 0.26 leaves no unswept strips.
ddsa: {gap_m: 0.26}
resources:
  distribution: corners
  count: 128
  radius_m: 0.05
  corner_inset_m: 1.746   # (7 - 1.746) sqrt(2) = 7.43 m from the centre
  clusters:
    - {count: 4, size: 32, columns: 4}
# The CPFA takes the set this project's GA evolved for this configuration
# (params/ch7-config4/, with its generations.csv); the DDSA has no parameters.
parameter_table: params/ch7-config4
