# swarm evolve ch5-set1 --algorithm mpfa_dynamic --distribution random --seed 1 --threads 2: stopped after 29 generations (not converged; diversity 0.043), best fitness 32.0096 per minute in its last generation
parameters:
  probability_of_switching_to_search: 0.9105930064
  probability_of_giving_up_search: 0
  uninformed_search_variation_rad: 0.01710757328
  rate_of_informed_search_decay: 0.2122484686
  rate_of_site_fidelity: 8.37936586
  rate_of_laying_pheromone: 10.77597395
  rate_of_pheromone_decay: 0.1097045188
