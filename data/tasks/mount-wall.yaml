format: 1
# An arm mounted on a wall (the half-space x < -0.2 is solid): its base stands on the
# wall's surface, turned so that its first joint's axis points out of the wall.
name: mount-wall
catalog: hebi-x
robot: {dof: {min: 2, max: 3}}
link_length: {min: 0.1, max: 0.4}
base: {position: [-0.2, 0, 0.6], rpy_deg: [0, 90, 0]}
targets:
  - {position: [0.2, 0.15, 0.5]}
  - {position: [0.15, -0.2, 0.7]}
  - {position: [0.25, 0.0, 0.35]}
obstacles:
  - {type: halfspace, point: [-0.2, 0, 0], normal: [1, 0, 0]}
  - {type: ground, z: 0.0}
