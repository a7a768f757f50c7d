algorithm: mpfa_t
arena: {width_m: 16, height_m: 16}
robots: {count: 64, survey: off}
transport: {regions: 16, scale_capacity: yes, base_capacity: 4, delivery_depots: 3, depot_speed_mps: 0.16, ideal: true, patience_s: 30, lane_offset_m: 0.12, depot_radius_m: 0.085}
physics: {contact_passes: 4}
resources: {distribution: edges, count: 128, edge_inset_m: 1, replenish: true}
