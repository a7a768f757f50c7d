# Chapter 3, Table 3.1: 24 robots, 10 x 10 m, 256 resources, 12 minutes, 4 nests of radius
# 0.25 m, partially clustered (1 x 64, 4 x 16, 16 x 4, 64 x 1). `--algorithm cpfa` runs the
# dissertation's CPFA: one central nest of radius 0.5 m (the 4 nests' total area).
name: ch3-mpfa
description: "ch. 3: resources collected in 12 minutes by 24 robots, 4 nests"
algorithm: mpfa_static
seed: 1
arena: {width_m: 10, height_m: 10}
# Pinned to the rules these figures were measured with (docs/model.md); the ch. 3 code's own rule,
# collision_rule: iant, is built but not run with the rest of that code's settings yet.
robots: {count: 24, collision_rule: cone, search_steps: on_arrival, informed_trip_patience: 0,
         density_count: around_resource, informed_turn: eq_5_2}
depots: {count: 4, radius_m: 0.25, placement: uniform}
resources:
  distribution: partially_clustered
  count: 256
  radius_m: 0.05   # the research code's FoodRadius (Table 3.1's text says 0.02 m)
stop: {duration_s: 720}
# "Collected" as the chapter 3-4 code counts it: every target no longer on the ground
# (iAnt-ARGoS lukey_development, iAnt_loop_functions::PostExperiment); the text's
# deliveries are resources_collected in every result.
metrics: {fraction: 0.88, collected: picked_up}
parameters:
  probability_of_switching_to_search: 0.7231
  probability_of_giving_up_search: 0.01476
  uninformed_search_variation_rad: 0.049200
  rate_of_informed_search_decay: 0.2058
  rate_of_site_fidelity: 14.15
  rate_of_laying_pheromone: 14.70
  rate_of_pheromone_decay: 0.02451
timing: {tick_rate_hz: 32, probability_check_period_s: 5.0, controller_clock_start: 0}
