# campos-dh-3pt with every joint limited to [-1.5, 1.5] rad (about +-86 degrees), as a
# cable or an end stop would limit it. Without limits two joints reach the three
# points; their angles then pass 1.5 rad, so with the limits the search needs more
# joints, and every target's angles and every trajectory row stay inside the limits
# (the URDF writes them, and `verify` checks them from the files).
format: 1
name: dh-joint-limits
catalog: dh
robot:
  dof: {min: 2, max: 5}
  joint_limits: {min: -1.5, max: 1.5}
link_length: {min: 0.0, max: 1.0}
targets:
  - position: [-0.08585, 0.022156, 0.180378]
  - position: [-0.156318, 0.080359, -0.078618]
  - position: [-0.324453, 0.331469, 0.390659]
solver:
  seeds: 8
  time_limit: 30
  rng_seed: 1
