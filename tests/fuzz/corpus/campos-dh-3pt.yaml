# A Campos et al. Table I style task: three points reached by a 2-DoF dh arm
# (r = [0.42, 0.35] m, alpha_2 = 1.1 rad, q drawn at random), no obstacles.
# Bounded synthesis should find a 2-DoF design.
format: 1
name: campos-dh-3pt
catalog: dh
robot:
  dof: {min: 2, max: 4}
link_length: {min: 0.0, max: 1.0}
targets:
  - position: [-0.08585, 0.022156, 0.180378]
  - position: [-0.156318, 0.080359, -0.078618]
  - position: [-0.324453, 0.331469, 0.390659]
solver:
  seeds: 8
  time_limit: 30
  rng_seed: 1
