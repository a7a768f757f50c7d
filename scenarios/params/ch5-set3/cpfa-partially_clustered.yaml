# ch5-set3, cpfa on partially_clustered resources: the research code's evolved set
# lukey11/Foraging-Swarm-Robot-ARGoS-1 @1af9bc0, CPFA/experiments/vary_robots_50by50/Powerlaw_CPFA_r96_50by50.xml
# (50.0x50.0 m, 96 robots); sigma is in degrees there, read with ToRadians: radians here.
algorithm: cpfa
distribution: partially_clustered
source: "lukey11/Foraging-Swarm-Robot-ARGoS-1@1af9bc0:CPFA/experiments/vary_robots_50by50/Powerlaw_CPFA_r96_50by50.xml"
parameters:
  probability_of_switching_to_search: 0.6208956127
  probability_of_giving_up_search: 0.001978677501
  uninformed_search_variation_rad: 0.034081798059   # 1.952743187 degrees
  rate_of_informed_search_decay: 0.3905500579
  rate_of_site_fidelity: 5.080247231
  rate_of_laying_pheromone: 12.2329631
  rate_of_pheromone_decay: 0.08091694767
