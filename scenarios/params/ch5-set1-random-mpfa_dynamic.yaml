# swarm evolve ch5-set1 --algorithm mpfa_dynamic --seed 1: fitness 29.4367 resources per minute, 26 generations (converged)
parameters:
  probability_of_switching_to_search: 0.59692681605650044
  probability_of_giving_up_search: 0.0036982559020276463
  uninformed_search_variation_rad: 0.10009599821658555
  rate_of_informed_search_decay: 0.11698998202385402
  rate_of_site_fidelity: 7.5283483878987356
  rate_of_laying_pheromone: 10.598413006537687
  rate_of_pheromone_decay: 0.099890019176134132
