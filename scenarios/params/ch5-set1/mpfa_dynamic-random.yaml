# ch5-set1, mpfa_dynamic on random resources: the research code's evolved set
# lukey11/Foraging-Swarm-Robot-ARGoS-1 @1af9bc0, Dynamic_MPFA/experiments/Random_dynamic_MPFA_10by10.xml
# (10.0x10.0 m, 24 robots); sigma is in degrees there, read with ToRadians: radians here.
algorithm: mpfa_dynamic
distribution: random
source: "lukey11/Foraging-Swarm-Robot-ARGoS-1@1af9bc0:Dynamic_MPFA/experiments/Random_dynamic_MPFA_10by10.xml"
parameters:
  probability_of_switching_to_search: 0.762031074299
  probability_of_giving_up_search: 0.00478270643286
  uninformed_search_variation_rad: 0.0250718272131   # 1.43650988399 degrees
  rate_of_informed_search_decay: 0.0670481532111
  rate_of_site_fidelity: 7.68253176908
  rate_of_laying_pheromone: 17.175587913
  rate_of_pheromone_decay: 0.0204419505565
