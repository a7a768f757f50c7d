# Chapter 4, Table 4.1 scalability: 4 robots, 1024 targets partially clustered in 15 x 15 m,
# 120 minutes (480 robot-minutes for every swarm size), 4 nests (MPFA) or one (--algorithm cpfa).
name: ch4-scalability-r4
algorithm: mpfa_static
arena: {width_m: 15, height_m: 15}
# No chapter 4 code was found (docs/model.md): the chapter 5 code's collision rule and search
# steps, its nearest known relative; and ours where those rules let a crowd hold a robot for
# good: a search step ends after 3 x its straight travel time (ch. 5 code: only on arrival).
robots: {count: 4, search_step_patience: 3}
depots: {count: 4, radius_m: 0.25, placement: uniform}
resources: {distribution: partially_clustered, count: 1024, radius_m: 0.05}
stop: {duration_s: 7200}
# "Collected" as the chapter 3-4 code counts it: every target no longer on the ground
# (iAnt-ARGoS lukey_development, iAnt_loop_functions::PostExperiment); the text's
# deliveries are resources_collected in every result.
metrics: {collected: picked_up}
timing: {tick_rate_hz: 32, probability_check_period_s: 5.0}
# Sets evolved for this size, one per algorithm (params/ch4-scalability-r4/, with their
# generations.csv): the text evolved a set per configuration.
parameter_table: params/ch4-scalability-r4
