# Campos et al. Fig. 7 situation (found among generated seeds 303, 403): 5 targets with tip axes of a 3-DoF arm, 3 (numbers 1, 4, 6) of a 4-DoF arm, 3 obstacles
format: 1
name: campos-fig7-subtask
catalog: dh
robot:
  dof: {min: 3, max: 3}
link_length: {min: 0.0, max: 0.6}
targets:
  - position: [0.0374916447, -0.989223758, 0.368382418]
    tip_axis: [-0.315675695, -0.648384084, -0.692782026]
  - position: [-0.458402943, -0.131207489, -0.0309242497]
    tip_axis: [-0.534227468, 0.719509394, 0.443742318]
  - position: [0.462320139, 0.577791657, -0.241507771]
    tip_axis: [-0.255218134, -0.819130102, -0.513701839]
  - position: [0.896640205, -0.412049637, 0.337702805]
    tip_axis: [0.403239168, -0.65705678, -0.636925868]
  - position: [0.981852257, -0.544173036, 0.220962028]
    tip_axis: [-0.124883015, 0.143470169, 0.981743624]
  - position: [0.943659412, -0.132388395, 0.053064806]
    tip_axis: [0.0943787319, -0.482687618, -0.870692436]
  - position: [0.428371447, 0.272399752, 0.170864448]
    tip_axis: [-0.0901995805, -0.168249329, 0.981608985]
  - position: [-0.164902845, 0.285681107, 0.26730456]
    tip_axis: [-0.880446899, 0.33592221, 0.334618478]
obstacles:
  - {type: sphere, center: [0.898157951, -0.081906902, 0.386407365], radius: 0.15}
  - {type: sphere, center: [-0.148255274, -0.041413018, -0.130442214], radius: 0.15}
  - {type: sphere, center: [0.70128012, 0.43202762, -0.137293823], radius: 0.15}
clearance: 0.02
solver: {seeds: 8, time_limit: 60, rng_seed: 1}
on_infeasible: max-subtask
