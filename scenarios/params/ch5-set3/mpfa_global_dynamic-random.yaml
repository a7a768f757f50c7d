# ch5-set3, mpfa_global_dynamic on random resources: the research code's evolved set
# lukey11/Foraging-Swarm-Robot-ARGoS-1 @1af9bc0, Global_dynamic_MPFA/experiments/vary_robots_50by50/Random_K-means_dynamic_r96_50by50.xml
# (50.0x50.0 m, 96 robots); sigma is in degrees there, read with ToRadians: radians here.
algorithm: mpfa_global_dynamic
distribution: random
source: "lukey11/Foraging-Swarm-Robot-ARGoS-1@1af9bc0:Global_dynamic_MPFA/experiments/vary_robots_50by50/Random_K-means_dynamic_r96_50by50.xml"
parameters:
  probability_of_switching_to_search: 0.832591626164
  probability_of_giving_up_search: 0.0217055735073
  uninformed_search_variation_rad: 0.0706838722905   # 4.04988756189 degrees
  rate_of_informed_search_decay: 0.185268107496
  rate_of_site_fidelity: 10.7752679112
  rate_of_laying_pheromone: 19.5769117291
  rate_of_pheromone_decay: 0.0698340104525
