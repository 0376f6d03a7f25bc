# A HEBI alphabet with stock and a base grid (docs/TUTORIAL.md): 2 to 4 joints of
# X8-9, X5-9 and X5-4 actuators with links between them, at most one X8-9, one X5-9
# and two X5-4 in stock, the base in one of 8 placements (x, y in {0, 0.2} m, turned
# 0 or 90 degrees) on a table. The search finds a 2-joint arm on one of them.
format: 1
name: hebi-stock-grid
catalog: hebi-x
robot:
  dof: {min: 2, max: 4}
  alphabet: [X8-9, X5-9, X5-4, link, end-effector]
  stock: {X8-9: 1, X5-9: 1, X5-4: 2}
base:
  grid: {x: [0.0, 0.2], y: [0.0, 0.2], yaw_deg: [0, 90]}
link_length: {min: 0.05, max: 0.4}
targets:
  - position: [0.45, 0.1, 0.25]
  - position: [0.3, -0.2, 0.15]
  - position: [0.35, 0.15, 0.4]
obstacles:
  - {type: ground, z: -0.01}
solver: {seeds: 8, rng_seed: 1}
