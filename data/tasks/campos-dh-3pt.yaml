# A Campos et al. style task (Table I protocol): three points made by a 2-DoF dh arm,
# no obstacles. The fewest modules that reach all three win.
format: 1
name: campos-dh-3pt
catalog: dh
robot:
  dof: {min: 2, max: 4}
link_length: {min: 0.0, max: 1.0}
targets:
  - position: [0.412, 0.215, 0.301]
  - position: [-0.118, 0.466, 0.254]
  - position: [0.083, -0.391, 0.512]
solver:
  seeds: 8
  time_limit: 30
  rng_seed: 1
