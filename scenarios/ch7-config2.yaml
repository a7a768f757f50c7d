# Chapter 7, Table 7.1 configuration 2: power-law clusters and 4 obstacles: 4 robots, 14 x 14 m,
# 128 cubes, 20 minutes. Run with --algorithm ddsa or cpfa.
name: ch7-config2
description: "ch. 7 configuration 2: power-law clusters and 4 obstacles"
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
  distribution: partially_clustered
  count: 128
  radius_m: 0.05
  # 1 cluster of 4 x 8, 2 of 4 x 4, 8 of 2 x 2 and 32 single cubes (ch. 7.7).
  clusters:
    - {count: 1, size: 32, columns: 4}
    - {count: 2, size: 16, columns: 4}
    - {count: 8, size: 4, columns: 2}
    - {count: 32, size: 1}
# Four 1 x 0.5 m synthetic rocks 3 to 5 m from the centre (the dissertation drew their places
# at random; they are fixed here so that every replicate meets the same rocks).
obstacles:
  - {centre: {x: 3.5, y: 1.0}, width_m: 1.0, height_m: 0.5}
  - {centre: {x: -1.5, y: 4.0}, width_m: 0.5, height_m: 1.0}
  - {centre: {x: -3.2, y: -2.6}, width_m: 1.0, height_m: 0.5}
  - {centre: {x: 2.0, y: -4.2}, width_m: 0.5, height_m: 1.0}
# The CPFA takes the set this project's GA evolved for this configuration
# (params/ch7-config2/, with its generations.csv); the DDSA has no parameters.
parameter_table: params/ch7-config2
