# A task as a new user might write it: five targets, four of them full poses, a 0.5 kg
# payload, a plate above the work area, and nine modules in the alphabet with stock
# (five actuator types of two housings, links, two brackets). No 3- or 4-joint arm is
# found; a 5-joint one is. bench/README.md, "Kinematic twins": what screening the
# actuators of one housing together saves here.
format: 1
name: user-orient6
catalog: hebi-x
robot:
  dof: {min: 3, max: 6}
  alphabet: [X8-16, X8-9, X5-9, X5-4, X5-1, link, X5LightLeft, X5LightRight, end-effector]
  stock: {X8-16: 1, X8-9: 2, X5-9: 2, X5-4: 2, X5-1: 2, link: 6, X5LightLeft: 1, X5LightRight: 1}
base:
  position: [0, 0, 0]
payload: 0.5
targets:
  - {position: [0.45, 0.1, 0.3], rpy_deg: [0, 90, 0]}
  - {position: [0.40, -0.15, 0.2], rpy_deg: [180, 0, 0]}
  - {position: [0.30, 0.25, 0.15], rpy_deg: [0, 90, 45]}
  - {position: [0.20, -0.30, 0.35], rpy_deg: [90, 0, 0]}
  - {position: [0.50, 0.00, 0.10], tip_axis: [0, 0, -1]}
obstacles:
  - {type: box, center: [0.35, 0, 0.45], size: [0.3, 0.6, 0.02]}
  - {type: ground, z: -0.01}
solver: {rng_seed: 5}
