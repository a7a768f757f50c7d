# ch5-set1, mpfa_dynamic on clustered resources: the research code's evolved set
# lukey11/Foraging-Swarm-Robot-ARGoS-1 @1af9bc0, Dynamic_MPFA/experiments/Cluster_dynamic_MPFA_10by10.xml
# (10.0x10.0 m, 24 robots); sigma is in degrees there, read with ToRadians: radians here.
algorithm: mpfa_dynamic
distribution: clustered
source: "lukey11/Foraging-Swarm-Robot-ARGoS-1@1af9bc0:Dynamic_MPFA/experiments/Cluster_dynamic_MPFA_10by10.xml"
parameters:
  probability_of_switching_to_search: 0.765015191742
  probability_of_giving_up_search: 0.0189370369448
  uninformed_search_variation_rad: 0.0641186250988   # 3.67372660634 degrees
  rate_of_informed_search_decay: 0.346149969858
  rate_of_site_fidelity: 1.376331398
  rate_of_laying_pheromone: 14.4422484524
  rate_of_pheromone_decay: 0.337487746208
