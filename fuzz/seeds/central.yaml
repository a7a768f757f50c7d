algorithm: MPFA_CENTRAL
depots: {count: 9, speed_mps: 0.032, capacity: 12, central_radius_m: 0.3, transport_speed_mps: 0.2}
parameters:
  probability_of_switching_to_search: 0.3
  probability_of_giving_up_search: 0.01
  uninformed_search_variation_rad: 0.2
  rate_of_informed_search_decay: 0.1
  rate_of_site_fidelity: 8
  rate_of_laying_pheromone: 9
  rate_of_pheromone_decay: 0.05
noise: {odometry_error: 0.05}
radio: {communication_radius_m: 3, depot_status_period_s: 0.5}
timing: {tick_rate_hz: 16, probability_check_period_s: 1, informed_decay_clock: steps}
metrics: {fraction: 0.5}
resources: {distribution: corners, count: 128, corner_inset_m: 1.5}
