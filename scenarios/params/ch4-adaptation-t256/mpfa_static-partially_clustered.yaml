# ch4-adaptation-t256, mpfa_static on partially clustered resources: evolved by this project's GA
# (no chapter 4 code was found): swarm evolve scenarios/ch4-adaptation-t256.yaml --algorithm mpfa_static --seed 1 --population 20 --placements 5 --generations 15 --min-generations 15 --from-scenario-set
# at 304ad05, started from the shipped set; 15 generations of 20 genomes x 5 placements
# (the text: up to 100 generations, 10 placements, 10 evolutions); fitness 17.775 resources per
# minute on its last generation's placements. Every generation: mpfa_static-generations.csv.
algorithm: mpfa_static
distribution: partially_clustered
source: "swarm evolve (this repository @304ad05): swarm evolve scenarios/ch4-adaptation-t256.yaml --algorithm mpfa_static --seed 1 --population 20 --placements 5 --generations 15 --min-generations 15 --from-scenario-set"
parameters:
  probability_of_switching_to_search: 0.926338399032912
  probability_of_giving_up_search: 0.0
  uninformed_search_variation_rad: 0.019731442283732734   # 1.131 degrees
  rate_of_informed_search_decay: 0.11698998202385402
  rate_of_site_fidelity: 4.849757859951577
  rate_of_laying_pheromone: 15.964267151108347
  rate_of_pheromone_decay: 0.07254536109229759
