# Every obstacle type of the format: a sphere, a rotated box, the ground and a mesh
# (a 0.2 m cube read with assimp, relative to this file), with a dh design search.
format: 1
name: obstacles-every-type
catalog: dh
robot:
  dof: {min: 2, max: 4}
link_length: {min: 0.05, max: 0.8}
targets:
  - position: [0.5, 0.2, 0.3]
  - position: [0.2, 0.5, 0.35]
  - position: [-0.3, 0.4, 0.25]
    tolerance: {position: 0.002}
obstacles:
  - {type: sphere, center: [0.45, -0.35, 0.3], radius: 0.15}
  - {type: box, center: [-0.5, -0.3, 0.2], size: [0.2, 0.3, 0.4], rpy_deg: [0, 0, 30]}
  - {type: ground, z: -0.05}
  - {type: mesh, file: meshes/cube.stl, scale: 1.0}
clearance: 0.02
on_infeasible: max-subtask
