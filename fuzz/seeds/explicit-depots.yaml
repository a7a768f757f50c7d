name: "explicit: depots"
description: 'two zones, listed'
algorithm: mpfa_static
seed: 18446744073709551615
replicates: 2
arena: {width_m: 8, height_m: 6, forage_inset_m: 0.1}
depots:
  count: 2
  placement: explicit
  radius_m: 0.3
  positions:
    - {x: -2, y: 0}
    - {x: 2.5, y: -1e-3}
resources: {distribution: random, count: 40}
stop: {duration_s: 60, collected_fraction: 0.5}
