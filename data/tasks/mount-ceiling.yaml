format: 1
# An arm hung upside down under a ceiling (the half-space z > 1.2 is solid): its base is
# bolted to the ceiling's surface and its first joint's axis points down.
name: mount-ceiling
catalog: hebi-x
robot: {dof: {min: 2, max: 3}}
link_length: {min: 0.1, max: 0.4}
base: {position: [0, 0, 1.2], rpy_deg: [180, 0, 0]}
targets:
  - {position: [0.35, 0.1, 0.85]}
  - {position: [0.2, -0.3, 0.9]}
  - {position: [-0.1, 0.35, 0.8]}
obstacles:
  - {type: halfspace, point: [0, 0, 1.2], normal: [0, 0, -1]}
