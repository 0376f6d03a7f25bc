# Romiti et al.'s peg-in-hole scenario with HEBI modules: four holes at the corners of a
# 12 cm square centred at [0.53, 0, 0.18], each entered along +x from a pre-insertion
# pose 5 cm back (eight targets with the tool axis along +x, visited hole by hole). The
# alphabet has three actuator types, links and a light bracket, each in stock; the base
# sits on a 0.2 m grid of mounting holes, turned 0 or 90 degrees (18 placements). No
# 3-joint arm is found (every 3-joint candidate is searched and given up on evidence);
# the first 4-joint candidate solves it. bench/PEG_IN_HOLE.md compares this run with
# the exhaustive one (solver.rank: effort: every 4-joint candidate searched, the design
# of least effort kept).
format: 1
name: romiti-peg-in-hole
catalog: hebi-x
robot:
  dof: {min: 3, max: 5}
  alphabet: [X8-9, X5-9, X5-4, link, X5LightLeft, end-effector]
  stock: {X8-9: 1, X5-9: 2, X5-4: 2, link: 5, X5LightLeft: 1}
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
