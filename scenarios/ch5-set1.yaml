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
# No parameters: each algorithm takes its shipped set (core/params.hpp): the CPFA / static
# set, the dynamic set (mpfa_dynamic, mpfa_central) or the global static set (mpfa_global_*).
timing:
  tick_rate_hz: 32
  probability_check_period_s: 5.0   # the MPFA code's cadence these parameters were evolved with
