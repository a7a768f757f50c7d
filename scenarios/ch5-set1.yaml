# Chapter 5, Table 5.2 experiment set 1: 24 robots, 10 x 10 m, 384 resources partially
# clustered (8 x 16, 32 x 4, 128 x 1; ch. 5.6), 4 static depots of radius 0.15 m (ch. 5.6.1);
# stop when 88% are collected.
name: ch5-set1
description: "ch. 5 set 1: time to collect 88% of 384 resources, 24 robots, 10 x 10 m"
algorithm: mpfa_static
seed: 1
arena: {width_m: 10, height_m: 10}
# Start places as that code's <distribute> blocks: uniform in a 1 x 1 m square around each MPFA
# zone, a 1.2 x 1.2 m square around the CPFA's nest (experiments/*_10by10.xml).
robots: {count: 24, start_square_m: 1.0, central_start_square_m: 1.2}
# Zones as the ch. 5 code had them (lukey11/Foraging-Swarm-Robot-ARGoS-1 @1af9bc0): a resource
# is delivered within 2 x NestRadius = 0.5 m of a zone's centre (CPFA_controller::IsInTheNest),
# resources are kept NestRadius = 0.25 m clear of it (loop functions, IsCollidingWithNest), a
# solid cylinder of radius 0.15 m stands at its centre (experiments/*_10by10.xml, cyl1..cyl4),
# and the CPFA's one nest is of the same size (NestRadius 0.25 in CPFA/ as in the MPFA folders).
depots:
  count: 4
  radius_m: 0.5
  clear_radius_m: 0.25
  marker_radius_m: 0.15
  cpfa_nest: one_zone
  placement: uniform
resources:
  distribution: partially_clustered
  count: 384
  radius_m: 0.05
stop:
  duration_s: 3600          # upper bound: one hour
  collected_fraction: 0.88
metrics: {fraction: 0.88}
# No parameters: each (algorithm, distribution) takes the set the research code evolved for it
# (params/ch5-set1/, each file naming its XML); mpfa_central, which has none, the shipped set.
parameter_table: params/ch5-set1
timing:
  tick_rate_hz: 32
  probability_check_period_s: 5.0   # the MPFA code's cadence these parameters were evolved with
