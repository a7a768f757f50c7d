# ch5-set3, mpfa_static on random resources: the research code's evolved set
# lukey11/Foraging-Swarm-Robot-ARGoS-1 @1af9bc0, Static_MPFA/experiments/vary_robots_50by50/Random_static_MPFA_r96_50by50.xml
# (50.0x50.0 m, 96 robots); sigma is in degrees there, read with ToRadians: radians here.
algorithm: mpfa_static
distribution: random
source: "lukey11/Foraging-Swarm-Robot-ARGoS-1@1af9bc0:Static_MPFA/experiments/vary_robots_50by50/Random_static_MPFA_r96_50by50.xml"
parameters:
  probability_of_switching_to_search: 0.818289073241
  probability_of_giving_up_search: 0.00558243941542
  uninformed_search_variation_rad: 0.00881388129832   # 0.504998199523 degrees
  rate_of_informed_search_decay: 0.259737415941
  rate_of_site_fidelity: 8.66762528512
  rate_of_laying_pheromone: 16.8769246846
  rate_of_pheromone_decay: 0.0433545784483
