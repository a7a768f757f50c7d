# ch5-set3, mpfa_static on partially_clustered resources: the research code's evolved set
# lukey11/Foraging-Swarm-Robot-ARGoS-1 @1af9bc0, Static_MPFA/experiments/vary_robots_50by50/Powerlaw_static_MPFA_r96_50by50.xml
# (50.0x50.0 m, 96 robots); sigma is in degrees there, read with ToRadians: radians here.
algorithm: mpfa_static
distribution: partially_clustered
source: "lukey11/Foraging-Swarm-Robot-ARGoS-1@1af9bc0:Static_MPFA/experiments/vary_robots_50by50/Powerlaw_static_MPFA_r96_50by50.xml"
parameters:
  probability_of_switching_to_search: 0.8036866222
  probability_of_giving_up_search: 0.006119433967
  uninformed_search_variation_rad: 0.0962316427119   # 5.513666983 degrees
  rate_of_informed_search_decay: 0.405377844
  rate_of_site_fidelity: 4.506004212
  rate_of_laying_pheromone: 10.94261107
  rate_of_pheromone_decay: 0.1550027189
