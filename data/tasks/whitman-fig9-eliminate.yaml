# Whitman & Choset Fig. 9 style: four targets with tip axes that a 2-joint HEBI arm
# reaches (made by modsynth gen-tasks --catalog hebi-x --dof 2 --points 4 --tip-axes
# --seed 9), started from 4 HEBI joints; joint elimination merges down to 2.
format: 1
name: whitman-fig9-eliminate
catalog: hebi-x
robot: {modules: [X8-16, link-inline, X8-9, link, X5-9, link, X5-4, link, end-effector], eliminate: true}
link_length: {min: 0.05, max: 0.4}
targets:
  - position: [-0.354843802, 0.04957749, 0.411719727]
    tip_axis: [-0.021723616, -0.136277824, -0.990432451]
  - position: [0.0762362454, 0.350085827, 0.411719727]
    tip_axis: [-0.134247855, 0.0319542513, -0.990432451]
  - position: [-0.163451985, 0.318834596, 0.411719727]
    tip_axis: [-0.123991275, -0.0605782506, -0.990432451]
  - position: [0.198136238, 0.298519819, 0.411719727]
    tip_axis: [-0.113486309, 0.0785138103, -0.990432451]
obstacles:
  - {type: ground, z: -0.01}
clearance: 0.02
solver: {seeds: 8, time_limit: 30, rng_seed: 1}
