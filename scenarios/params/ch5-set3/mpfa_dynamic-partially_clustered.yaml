# ch5-set3, mpfa_dynamic on partially_clustered resources: the research code's evolved set
# lukey11/Foraging-Swarm-Robot-ARGoS-1 @1af9bc0, Dynamic_MPFA/experiments/vary_robots_50by50/Powerlaw_dynamic_MPFA_r96_50by50.xml
# (50.0x50.0 m, 96 robots); sigma is in degrees there, read with ToRadians: radians here.
algorithm: mpfa_dynamic
distribution: partially_clustered
source: "lukey11/Foraging-Swarm-Robot-ARGoS-1@1af9bc0:Dynamic_MPFA/experiments/vary_robots_50by50/Powerlaw_dynamic_MPFA_r96_50by50.xml"
parameters:
  probability_of_switching_to_search: 0.763523133
  probability_of_giving_up_search: 0.01185987169
  uninformed_search_variation_rad: 0.044595226153   # 2.555118245 degrees
  rate_of_informed_search_decay: 0.20659906151
  rate_of_site_fidelity: 4.529431584
  rate_of_laying_pheromone: 15.80891818
  rate_of_pheromone_decay: 0.1789648484
