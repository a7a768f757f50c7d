# ch4-scalability-r64, cpfa on partially clustered resources: evolved by this project's GA
# (no chapter 4 code was found): swarm evolve scenarios/ch4-scalability-r64.yaml --algorithm cpfa --seed 1 --population 20 --placements 5 --generations 15 --min-generations 15 --from-scenario-set
# at 7d1f05a, with robots.search_step_patience 3 (the set before, of f7e3eaf, was evolved
# without it), from the shipped set (the scenario without its parameter_table); 15 generations
# of 20 genomes x 5 placements (the text: up to 100 generations, 10 placements, 10 evolutions);
# fitness 45.9733 resources per minute on its last generation's placements. Every
# generation: cpfa-generations.csv.
algorithm: cpfa
distribution: partially_clustered
source: "swarm evolve (this repository @7d1f05a, search_step_patience 3): swarm evolve scenarios/ch4-scalability-r64.yaml --algorithm cpfa --seed 1 --population 20 --placements 5 --generations 15 --min-generations 15 --from-scenario-set"
parameters:
  probability_of_switching_to_search: 0.7231
  probability_of_giving_up_search: 0.0
  uninformed_search_variation_rad: 0.04920083161372015   # 2.819 degrees
  rate_of_informed_search_decay: 0.5486877340869722
  rate_of_site_fidelity: 14.15
  rate_of_laying_pheromone: 15.361208807582123
  rate_of_pheromone_decay: 0.16610552773561096
