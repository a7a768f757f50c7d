# A chapter 5 set 1 variant small enough for tests: 8 robots, 2 static depots as in ch5-set1.yaml,
# 10 x 10 m, 384 resources partially clustered, 2 simulated minutes.
name: ch5-small
description: "ch. 5 set 1, small: 8 robots, 2 depots, 2 minutes"
algorithm: mpfa_static
arena: {width_m: 10, height_m: 10}
robots: {count: 8}
depots: {count: 2, radius_m: 0.5, clear_radius_m: 0.25, marker_radius_m: 0.15, cpfa_nest: one_zone, placement: uniform}  # as ch5-set1.yaml
resources: {distribution: partially_clustered, count: 384, radius_m: 0.05}
stop: {duration_s: 120}
metrics: {fraction: 0.88}
parameters:
  probability_of_switching_to_search: 0.7231
  probability_of_giving_up_search: 0.01476
  uninformed_search_variation_rad: 0.049200   # 2.819 degrees
  rate_of_informed_search_decay: 0.2058
  rate_of_site_fidelity: 14.15
  rate_of_laying_pheromone: 14.70
  rate_of_pheromone_decay: 0.02451
timing: {tick_rate_hz: 32, probability_check_period_s: 5.0}
