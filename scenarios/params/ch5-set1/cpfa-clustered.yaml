# ch5-set1, cpfa on clustered resources: the research code's evolved set
# lukey11/Foraging-Swarm-Robot-ARGoS-1 @1af9bc0, CPFA/experiments/Cluster_CPFA_10by10.xml
# (10.0x10.0 m, 24 robots); sigma is in degrees there, read with ToRadians: radians here.
algorithm: cpfa
distribution: clustered
source: "lukey11/Foraging-Swarm-Robot-ARGoS-1@1af9bc0:CPFA/experiments/Cluster_CPFA_10by10.xml"
parameters:
  probability_of_switching_to_search: 0.3637176255
  probability_of_giving_up_search: 0.00297618325581
  uninformed_search_variation_rad: 0.0466593838544   # 2.67338576954 degrees
  rate_of_informed_search_decay: 0.253110502082
  rate_of_site_fidelity: 1.42036207003
  rate_of_laying_pheromone: 8.98846470854
  rate_of_pheromone_decay: 0.063119269938
