# ch7-config4, cpfa on corners resources: evolved by this project's GA (ch. 7 ran in
# Gazebo on Swarmie code; no ARGoS set exists): swarm evolve scenarios/ch7-config4.yaml --algorithm cpfa --seed 1 --population 30 --placements 10 --generations 20 --min-generations 20 --from-scenario-set
# at cdb4e98, started from the shipped set, under this scenario's pinned rules; 20
# generations of 30 genomes x 10 placements; fitness 0.9700 resources per minute on its
# last generation's placements. Every generation: cpfa-generations.csv.
algorithm: cpfa
distribution: corners
source: "swarm evolve (this repository @cdb4e98): swarm evolve scenarios/ch7-config4.yaml --algorithm cpfa --seed 1 --population 30 --placements 10 --generations 20 --min-generations 20 --from-scenario-set"
parameters:
  probability_of_switching_to_search: 0.7556723632732842
  probability_of_giving_up_search: 0.0
  uninformed_search_variation_rad: 0.0   # 0 degrees
  rate_of_informed_search_decay: 0.1276668329284784
  rate_of_site_fidelity: 13.971127736017975
  rate_of_laying_pheromone: 13.824842569758959
  rate_of_pheromone_decay: 0.0022478032814898016
