# ch5-set3, mpfa_global_dynamic on partially_clustered resources: the research code's evolved set
# lukey11/Foraging-Swarm-Robot-ARGoS-1 @1af9bc0, Global_dynamic_MPFA/experiments/vary_robots_50by50/Powerlaw_K-means_dynamic_r96_50by50.xml
# (50.0x50.0 m, 96 robots); sigma is in degrees there, read with ToRadians: radians here.
algorithm: mpfa_global_dynamic
distribution: partially_clustered
source: "lukey11/Foraging-Swarm-Robot-ARGoS-1@1af9bc0:Global_dynamic_MPFA/experiments/vary_robots_50by50/Powerlaw_K-means_dynamic_r96_50by50.xml"
parameters:
  probability_of_switching_to_search: 0.7885007301
  probability_of_giving_up_search: 0.03674236025
  uninformed_search_variation_rad: 0.0589285439293   # 3.37635686 degrees
  rate_of_informed_search_decay: 0.1707287342
  rate_of_site_fidelity: 6.275267911
  rate_of_laying_pheromone: 19.46639901
  rate_of_pheromone_decay: 0.06983401045
