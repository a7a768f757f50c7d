# Chapter 3, Table 3.1 with 2 nests of radius 0.35 m (the nests' total area equals the CPFA's
# 0.5 m nest): 24 robots, 10 x 10 m, 256 resources partially clustered, 12 minutes.
name: ch3-mpfa-2nests
algorithm: mpfa_static
arena: {width_m: 10, height_m: 10}
# Pinned to the rules these figures were measured with (docs/model.md); the ch. 3 code's own rule,
# collision_rule: iant, is built but not run with the rest of that code's settings yet.
robots: {count: 24, collision_rule: cone, search_steps: on_arrival, informed_trip_patience: 0,
         density_count: around_resource, informed_turn: eq_5_2}
depots: {count: 2, radius_m: 0.35, placement: uniform}
resources: {distribution: partially_clustered, count: 256, radius_m: 0.05}
stop: {duration_s: 720}
# "Collected" as the chapter 3-4 code counts it: every target no longer on the ground
# (iAnt-ARGoS lukey_development, iAnt_loop_functions::PostExperiment); the text's
# deliveries are resources_collected in every result.
metrics: {collected: picked_up}
parameters:
  probability_of_switching_to_search: 0.7231
  probability_of_giving_up_search: 0.01476
  uninformed_search_variation_rad: 0.049200   # 2.819 degrees
  rate_of_informed_search_decay: 0.2058
  rate_of_site_fidelity: 14.15
  rate_of_laying_pheromone: 14.70
  rate_of_pheromone_decay: 0.02451
timing: {tick_rate_hz: 32, probability_check_period_s: 5.0, controller_clock_start: 0}
