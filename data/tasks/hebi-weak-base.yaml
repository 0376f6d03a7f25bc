format: 1
# A weak base actuator (X5-4, 4 N m) turns two X8-16 and a 2 kg payload about a vertical
# axis: gravity asks nothing of it, the motion's inertia does.
name: hebi-weak-base
catalog: hebi-x
robot: {modules: [X5-4, X5HeavyRightOutside, X8-16, link, X8-16, link, end-effector]}
link_length: {min: 0.1, max: 0.4}
targets:
  - {position: [0.45, 0.0, 0.25]}
  - {position: [0.0, 0.45, 0.25]}
  - {position: [-0.45, 0.0, 0.25]}
payload: 2.0
