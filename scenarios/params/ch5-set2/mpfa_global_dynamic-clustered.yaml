# ch5-set2, mpfa_global_dynamic on clustered resources: the research code's evolved set
# lukey11/Foraging-Swarm-Robot-ARGoS-1 @1af9bc0, Global_dynamic_MPFA/experiments/vary_arena_size_same_forage_rate/Cluster_K-means_dynamical_r24_10by10.xml
# (10.0x10.0 m, 24 robots); sigma is in degrees there, read with ToRadians: radians here.
algorithm: mpfa_global_dynamic
distribution: clustered
source: "lukey11/Foraging-Swarm-Robot-ARGoS-1@1af9bc0:Global_dynamic_MPFA/experiments/vary_arena_size_same_forage_rate/Cluster_K-means_dynamical_r24_10by10.xml"
parameters:
  probability_of_switching_to_search: 0.890354534726
  probability_of_giving_up_search: 0.0370858251426
  uninformed_search_variation_rad: 0.0471732155714   # 2.7028261583 degrees
  rate_of_informed_search_decay: 0.256189360883
  rate_of_site_fidelity: 1.59188838948
  rate_of_laying_pheromone: 19.3558863
  rate_of_pheromone_decay: 0.235834934278
