# ch5-set3, mpfa_global_static on partially_clustered resources: the research code's evolved set
# lukey11/Foraging-Swarm-Robot-ARGoS-1 @1af9bc0, Global_static_MPFA/experiments/vary_robots_50by50/Powerlaw_K-means_static_r96_50by50.xml
# (50.0x50.0 m, 96 robots); sigma is in degrees there, read with ToRadians: radians here.
algorithm: mpfa_global_static
distribution: partially_clustered
source: "lukey11/Foraging-Swarm-Robot-ARGoS-1@1af9bc0:Global_static_MPFA/experiments/vary_robots_50by50/Powerlaw_K-means_static_r96_50by50.xml"
parameters:
  probability_of_switching_to_search: 0.934445431
  probability_of_giving_up_search: 0.02204903818
  uninformed_search_variation_rad: 0.038442808174   # 2.202610661 degrees
  rate_of_informed_search_decay: 0.660736733
  rate_of_site_fidelity: 9.400942324
  rate_of_laying_pheromone: 18.86127205
  rate_of_pheromone_decay: 0.2305972039
