# After Whitman & Choset: four targets on a square in a vertical plane, the tip axis
# against the plane normal, four joints, base free on a small plate.
format: 1
name: hebi-square-4
catalog: hebi-x
robot:
  modules: [X8-9, link, X5-9, link, X5-9, link, X5-4, link, end-effector]
link_length: {min: 0.05, max: 0.5}
base:
  region: {min: [-0.1, -0.1, 0.0], max: [0.1, 0.1, 0.0]}
targets:
  - {position: [0.5, -0.1, 0.2], tip_axis: [1, 0, 0]}
  - {position: [0.5, 0.1, 0.2], tip_axis: [1, 0, 0]}
  - {position: [0.5, 0.1, 0.4], tip_axis: [1, 0, 0]}
  - {position: [0.5, -0.1, 0.4], tip_axis: [1, 0, 0]}
obstacles:
  - {type: ground, z: -0.05}
objective: {path: 500, joints: 200, torque: 20, length: 1}
solver: {seeds: 8, time_limit: 30, rng_seed: 3, threads: 0}
