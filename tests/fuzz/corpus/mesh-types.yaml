# Fuzz corpus: every mesh reader the corpus holds, beside primitives.
format: 1
catalog: hebi-x
robot: {modules: [X5-9, link, X5-4, link, end-effector]}
link_length: {min: 0.05, max: 0.4}
targets:
  - {position: [0.3, 0.1, 0.2], tip_axis: [0, 0, -1], tolerance: {position: 0.002, angle_deg: 2}}
  - {position: [0.2, -0.2, 0.3], rpy_deg: [180, 0, 30]}
obstacles:
  - {type: mesh, file: meshes/tetra.stl, scale: 2.0}
  - {type: mesh, file: meshes/square.ply}
  - {type: sphere, center: [0.5, 0.5, 0.5], radius: 0.1}
base: {grid: {x: [0, 0.1], y: [0], yaw_deg: [0, 90]}}
solver: {seeds: 2, time_limit: 2, rng_seed: 18446744073709551615, threads: 1}
planning: {planner: rrtstar, iterations_per_segment: 100, time_per_segment: 0.5, refine_rounds: 1}
