format: 1
name: dh
description: >-
  The module of Campos et al., "Task-Based Design of Ad-hoc Modular Manipulators"
  (Def. 1): one revolute actuator and one link. Module j rotates by theta_j about z_j,
  has a fixed actuator offset d along z_j, then a link of length r_j in
  [link_length.min, link_length.max] along x, then a twist alpha_{j+1} in [0, pi]
  about the link. The first joint axis is the world z axis. No masses, no joint limits.
modules:
  - name: dh-module
    type: dh-module
    offset: 0.055          # Campos et al.: "for the X-series actuators they are 5.5 cm"
    twist: {min: 0.0, max: 3.141592653589793}
    # Nominal limits for the URDF and the trajectory's timing only (no masses, so no
    # torque rows): an X5-9's peak torque and speed (hebi_description actuator.xacro),
    # and an estimated acceleration.
    peak_torque: 13.0
    max_speed: 1.466
    max_acceleration: 5.0
    # Drawn only (an estimate of an X-series housing): the joint as a box around the
    # offset, the link as a tube.
    box: {size: [0.06, 0.06, 0.055], center: [0, 0, 0.0275]}
    tube_radius: 0.015
