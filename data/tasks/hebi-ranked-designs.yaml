# Ranking designs (solver.keep): three points for an arm of two to three HEBI
# actuators (X5-4, X5-9, X8-9 in any strongest-first order, links between them), on
# four base placements. No 2-joint arm is found; every 3-joint candidate (module
# sequence and placement) is searched, and the four designs with the lowest NLP
# objective are written, design 1 the best. With keep: 1 the first design found is
# taken (design 2 here).
format: 1
name: hebi-ranked-designs
catalog: hebi-x
robot:
  dof: {min: 2, max: 3}
  alphabet: [X5-4, X5-9, X8-9, link, end-effector]
base:
  grid: {x: [0.0, 0.1], y: [0.0], yaw_deg: [0, 90]}
link_length: {min: 0.05, max: 0.4}
targets:
  - position: [0.35, 0.1, 0.25]
  - position: [0.3, -0.15, 0.2]
  - position: [0.25, 0.05, 0.35]
obstacles:
  - {type: ground, z: -0.01}
solver: {seeds: 8, rng_seed: 1, keep: 4}
