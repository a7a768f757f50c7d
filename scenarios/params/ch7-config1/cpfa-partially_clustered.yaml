# ch7-config1, cpfa on partially_clustered resources: evolved by this project's GA (ch. 7 ran in
# Gazebo on Swarmie code; no ARGoS set exists): swarm evolve scenarios/ch7-config1.yaml --algorithm cpfa --seed 1 --population 30 --placements 10 --generations 20 --min-generations 20 --from-scenario-set
# at cdb4e98, started from the shipped set, under this scenario's pinned rules; 20
# generations of 30 genomes x 10 placements; fitness 1.8100 resources per minute on its
# last generation's placements. Every generation: cpfa-generations.csv.
algorithm: cpfa
distribution: partially_clustered
source: "swarm evolve (this repository @cdb4e98): swarm evolve scenarios/ch7-config1.yaml --algorithm cpfa --seed 1 --population 30 --placements 10 --generations 20 --min-generations 20 --from-scenario-set"
parameters:
  probability_of_switching_to_search: 0.7231
  probability_of_giving_up_search: 0.00019759038127549
  uninformed_search_variation_rad: 0.04920083161372015   # 2.819 degrees
  rate_of_informed_search_decay: 0.16557038241695565
  rate_of_site_fidelity: 4.189109077347107
  rate_of_laying_pheromone: 14.307115681585026
  rate_of_pheromone_decay: 0.02891262891559119
