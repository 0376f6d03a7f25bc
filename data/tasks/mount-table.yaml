format: 1
# An arm standing on a table top 0.75 m high (everything below it solid), free to stand
# anywhere in a 30 cm square of it.
name: mount-table
catalog: hebi-x
robot: {dof: {min: 2, max: 3}}
link_length: {min: 0.1, max: 0.4}
base: {region: {min: [-0.15, -0.15, 0.75], max: [0.15, 0.15, 0.75]}}
targets:
  - {position: [0.4, 0.1, 0.95]}
  - {position: [0.3, -0.25, 1.05]}
  - {position: [0.1, 0.35, 0.9]}
obstacles:
  - {type: ground, z: 0.75}
