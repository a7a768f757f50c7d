# ch5-set3, mpfa_static on clustered resources: the research code's evolved set
# lukey11/Foraging-Swarm-Robot-ARGoS-1 @1af9bc0, Static_MPFA/experiments/vary_robots_50by50/Cluster_static_MPFA_r96_50by50.xml
# (50.0x50.0 m, 96 robots); sigma is in degrees there, read with ToRadians: radians here.
algorithm: mpfa_static
distribution: clustered
source: "lukey11/Foraging-Swarm-Robot-ARGoS-1@1af9bc0:Static_MPFA/experiments/vary_robots_50by50/Cluster_static_MPFA_r96_50by50.xml"
parameters:
  probability_of_switching_to_search: 0.789084171088
  probability_of_giving_up_search: 0.00665642851829
  uninformed_search_variation_rad: 0.183649404136   # 10.5223357671 degrees
  rate_of_informed_search_decay: 0.551018272063
  rate_of_site_fidelity: 0.344383138962
  rate_of_laying_pheromone: 5.0082974604
  rate_of_pheromone_decay: 0.266650859406
