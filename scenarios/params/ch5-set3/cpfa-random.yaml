# ch5-set3, cpfa on random resources: the research code's evolved set
# lukey11/Foraging-Swarm-Robot-ARGoS-1 @1af9bc0, CPFA/experiments/vary_robots_50by50/Random_CPFA_r96_50by50.xml
# (50.0x50.0 m, 96 robots); sigma is in degrees there, read with ToRadians: radians here.
algorithm: cpfa
distribution: random
source: "lukey11/Foraging-Swarm-Robot-ARGoS-1@1af9bc0:CPFA/experiments/vary_robots_50by50/Random_CPFA_r96_50by50.xml"
parameters:
  probability_of_switching_to_search: 0.878073599953
  probability_of_giving_up_search: 0.000981171745813
  uninformed_search_variation_rad: 0.021504212253   # 1.23210060385 degrees
  rate_of_informed_search_decay: 0.527989613807
  rate_of_site_fidelity: 8.74013239164
  rate_of_laying_pheromone: 15.4774614894
  rate_of_pheromone_decay: 0.0987146253963
