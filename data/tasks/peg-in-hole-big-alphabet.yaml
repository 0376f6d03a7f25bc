# Romiti et al.'s peg-in-hole task (data/tasks/romiti-peg-in-hole.yaml) over HEBI's
# whole X-series alphabet: six actuator types in any order, the link or one of three
# brackets between two actuators, the base on 18 placements. A level has 6^n * 4^(n-1)
# * 18 candidates (62,208 with 3 joints, 1.5 million with 4): too many to race, so the
# search draws them as genomes of sub-assemblies (solver.search: auto takes the genetic
# search past 2,000 candidates; result.json's levels say "search": "genetic").
format: 1
name: peg-in-hole-big-alphabet
catalog: hebi-x
robot:
  dof: {min: 3, max: 5}
  order: any
  alphabet: [X5-1, X5-4, X5-9, X8-3, X8-9, X8-16, link, X5LightLeft, X5LightRight, X5HeavyLeftInside,
             end-effector]
  stock: {link: 5}
base:
  grid: {x: [-0.2, 0.0, 0.2], y: [-0.2, 0.0, 0.2], yaw_deg: [0, 90]}
link_length: {min: 0.05, max: 0.4}
targets:
  - {position: [0.48, 0.06, 0.24], tip_axis: [1, 0, 0]}
  - {position: [0.53, 0.06, 0.24], tip_axis: [1, 0, 0]}
  - {position: [0.48, -0.06, 0.24], tip_axis: [1, 0, 0]}
  - {position: [0.53, -0.06, 0.24], tip_axis: [1, 0, 0]}
  - {position: [0.48, -0.06, 0.12], tip_axis: [1, 0, 0]}
  - {position: [0.53, -0.06, 0.12], tip_axis: [1, 0, 0]}
  - {position: [0.48, 0.06, 0.12], tip_axis: [1, 0, 0]}
  - {position: [0.53, 0.06, 0.12], tip_axis: [1, 0, 0]}
obstacles:
  - {type: ground, z: -0.01}
solver: {seeds: 8, rng_seed: 1}
