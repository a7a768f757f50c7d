# swarm evolve ch5-set1 --algorithm mpfa_static --distribution random --seed 1: stopped after 27 generations (not converged; diversity 0.072), best fitness 30.5015 per minute in its last generation
parameters:
  probability_of_switching_to_search: 0.6231067339
  probability_of_giving_up_search: 0
  uninformed_search_variation_rad: 0.04659476738
  rate_of_informed_search_decay: 0.2105413984
  rate_of_site_fidelity: 18.97962556
  rate_of_laying_pheromone: 10.04605431
  rate_of_pheromone_decay: 0.08139151128
