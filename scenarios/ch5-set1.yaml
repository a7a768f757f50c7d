# Chapter 5, Table 5.2 experiment set 1: 24 robots, 10 x 10 m, 384 resources partially
# clustered (8 x 16, 32 x 4, 128 x 1; ch. 5.6), 4 static depots of radius 0.15 m (ch. 5.6.1);
# stop when 88% are collected.
name: ch5-set1
description: "ch. 5 set 1: time to collect 88% of 384 resources, 24 robots, 10 x 10 m"
algorithm: mpfa_static
seed: 1
arena: {width_m: 10, height_m: 10}
robots: {count: 24}
depots: {count: 4, radius_m: 0.15, placement: uniform}
resources:
  distribution: partially_clustered
  count: 384
  radius_m: 0.05
stop:
  duration_s: 3600          # upper bound: one hour
  collected_fraction: 0.88
metrics: {fraction: 0.88}
# The CPFA / static MPFA set shipped with the research code (sigma 2.819 degrees).
parameters:
  probability_of_switching_to_search: 0.7231
  probability_of_giving_up_search: 0.01476
  uninformed_search_variation_rad: 0.049200
  rate_of_informed_search_decay: 0.2058
  rate_of_site_fidelity: 14.15
  rate_of_laying_pheromone: 14.70
  rate_of_pheromone_decay: 0.02451
timing:
  tick_rate_hz: 32
  probability_check_period_s: 5.0   # the MPFA code's cadence these parameters were evolved with
