format: 1
# An arm bolted to the floor, its base housing resting on it.
name: mount-floor
catalog: hebi-x
robot: {dof: {min: 2, max: 3}}
link_length: {min: 0.1, max: 0.4}
targets:
  - {position: [0.4, 0.1, 0.2]}
  - {position: [0.3, -0.25, 0.3]}
  - {position: [0.1, 0.35, 0.15]}
obstacles:
  - {type: ground, z: 0.0}
