%YAML 1.2
---
arena: &sq {width_m: 12, height_m: 12}
resources:
  distribution: clustered
  count: 192
  clusters: [{count: 3, size: 64, columns: 8}]
obstacles:
  - centre: &c {x: 4, y: 4}
    width_m: 1
    height_m: 0.5
ddsa: {gap_m: !!float 0.41}
algorithm: ddsa
name: |
  multi
  line
...
