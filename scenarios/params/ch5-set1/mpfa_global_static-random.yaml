# ch5-set1, mpfa_global_static on random resources: the research code's evolved set
# lukey11/Foraging-Swarm-Robot-ARGoS-1 @1af9bc0, Global_static_MPFA/experiments/Random_static_K-means_10by10.xml
# (10.0x10.0 m, 24 robots); sigma is in degrees there, read with ToRadians: radians here.
algorithm: mpfa_global_static
distribution: random
source: "lukey11/Foraging-Swarm-Robot-ARGoS-1@1af9bc0:Global_static_MPFA/experiments/Random_static_K-means_10by10.xml"
parameters:
  probability_of_switching_to_search: 0.978536327199
  probability_of_giving_up_search: 0.00701225122426
  uninformed_search_variation_rad: 0.0297124007893   # 1.70239516443 degrees
  rate_of_informed_search_decay: 1.06528410505
  rate_of_site_fidelity: 17.2099962576
  rate_of_laying_pheromone: 18.3666577944
  rate_of_pheromone_decay: 0.225359473433
