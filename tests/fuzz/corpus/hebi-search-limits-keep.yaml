# For the fuzzer: a HEBI search with every key of the discrete search (alphabet with a
# bracket, stock, any order), joint and load limits, a base grid and designs ranked by
# effort.
format: 1
name: hebi-search-limits-keep
catalog: hebi-x
robot:
  dof: {min: 2, max: 3}
  alphabet: [X5-4, X5-9, link, X5LightLeft, end-effector]
  stock: {X5LightLeft: 1, X5-9: 2}
  order: any
  joint_limits: {min: -2.0, max: 2.0}
  max_carried_mass: {X5-9: 1.5, link: 1.2}
base:
  grid: {x: [0.0, 0.1], y: [0.0], yaw_deg: [0, 90]}
link_length: {min: 0.05, max: 0.4}
targets:
  - position: [0.35, 0.1, 0.25]
  - position: [0.3, -0.15, 0.2]
obstacles:
  - {type: ground, z: -0.01}
solver: {seeds: 8, rng_seed: 1, keep: 2, rank: effort}
