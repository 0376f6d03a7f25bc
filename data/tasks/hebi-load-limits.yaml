# Load limits (robot.max_carried_mass): the three points of hebi-ranked-designs for an
# arm of two to three HEBI actuators, where the X5-4 may carry at most 0.32 kg (a
# figure for this example: HEBI publishes none). Every sequence with an X5-4 below
# another actuator is left out before any start (it carries at least an actuator, two
# links and the tool), and where an X5-4 is the last joint its link and the tool must
# weigh 0.32 kg or less: that link is at most 177 mm long (0.199 + 0.4 x 0.177 kg,
# and 0.05 kg of tool). result.json's `loads` gives each limited module's load from
# the URDF's masses.
format: 1
name: hebi-load-limits
catalog: hebi-x
robot:
  dof: {min: 2, max: 3}
  alphabet: [X5-4, X5-9, X8-9, link, end-effector]
  max_carried_mass: {X5-4: 0.32}
base:
  grid: {x: [0.0, 0.1], y: [0.0], yaw_deg: [0, 90]}
link_length: {min: 0.05, max: 0.4}
targets:
  - position: [0.35, 0.1, 0.25]
  - position: [0.3, -0.15, 0.2]
  - position: [0.25, 0.05, 0.35]
obstacles:
  - {type: ground, z: -0.01}
solver: {seeds: 8, rng_seed: 1}
