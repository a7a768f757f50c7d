# ch5-set4, mpfa_central on partially_clustered resources: the research code's evolved set
# (central delivery has no research code: MPFA_dynamic's set 1 values, ch. 5.7.5)
# lukey11/Foraging-Swarm-Robot-ARGoS-1 @1af9bc0, Dynamic_MPFA/experiments/Powerlaw_dynamic_MPFA_10by10.xml
# (10.0x10.0 m, 24 robots); sigma is in degrees there, read with ToRadians: radians here.
algorithm: mpfa_central
distribution: partially_clustered
source: "lukey11/Foraging-Swarm-Robot-ARGoS-1@1af9bc0:Dynamic_MPFA/experiments/Powerlaw_dynamic_MPFA_10by10.xml"
parameters:
  probability_of_switching_to_search: 0.7635231330204999
  probability_of_giving_up_search: 0.011859871688829999
  uninformed_search_variation_rad: 0.0445952261559   # 2.5551182451649996 degrees
  rate_of_informed_search_decay: 0.20659906153454999
  rate_of_site_fidelity: 4.5294315835400001
  rate_of_laying_pheromone: 15.808918182700001
  rate_of_pheromone_decay: 0.17896484838224999
