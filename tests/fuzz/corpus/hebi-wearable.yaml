# After Whitman & Choset's backpack arm (Sec. IV-B): three targets with tip axes on an
# overhead plate, three actuators, the user as a sphere and two boxes, torque limits on.
format: 1
name: hebi-wearable
catalog: hebi-x
robot:
  modules: [X5-9, link, X5-9, link, X5-4, link, end-effector]
link_length: {min: 0.05, max: 0.5}
base:
  position: [0.0, 0.0, 0.0]
  rpy_deg: [0, 0, 0]
targets:
  - position: [0.35, 0.20, 0.45]
    tip_axis: [0, 0, 1]
  - position: [0.45, 0.00, 0.45]
    tip_axis: [0, 0, 1]
  - position: [0.35, -0.20, 0.45]
    tip_axis: [0, 0, 1]
    tolerance: {position: 0.001, angle_deg: 2.0}
obstacles:
  - {type: sphere, center: [-0.25, 0.0, 0.2], radius: 0.18}     # the user's head
  - {type: box, center: [-0.25, 0.0, -0.25], size: [0.3, 0.4, 0.5]}   # torso
  - {type: box, center: [0.3, 0.0, 0.62], size: [1.2, 1.2, 0.2], rpy_deg: [0, 0, 0]}  # ceiling
clearance: 0.02
payload: 0.1
waypoints_per_target: 4
solver:
  seeds: 8
  time_limit: 30
  rng_seed: 1
