# Campos et al. Fig. 5/6 situation (found among generated seeds 101, 201): 5 targets with tip axes of one 3-DoF arm, 1 (number 3) of another, 1 obstacle
format: 1
name: campos-fig5-subtask
catalog: dh
robot:
  dof: {min: 3, max: 3}
link_length: {min: 0.0, max: 0.6}
targets:
  - position: [0.141509501, -0.402959774, 0.0508284416]
    tip_axis: [-0.751078705, -0.659500562, -0.0306559626]
  - position: [0.237890251, 0.0433610344, 0.0085006536]
    tip_axis: [0.331313521, -0.943384421, 0.0160369888]
  - position: [0.0397974797, 0.200314285, 0.0357472097]
    tip_axis: [0.988193455, -0.152807276, 0.0111189967]
  - position: [-0.378054005, 0.442376785, 0.0134330602]
    tip_axis: [-0.120514406, 0.154841548, 0.980561254]
  - position: [-0.246620634, -0.127901178, 0.122125874]
    tip_axis: [-0.239316869, 0.969971555, -0.0433891615]
  - position: [-0.382870995, -0.224575656, 0.145995054]
    tip_axis: [-0.715270774, 0.675466831, -0.179254789]
obstacles:
  - {type: sphere, center: [-0.0775154182, 0.388099321, 0.326216371], radius: 0.15}
clearance: 0.02
solver: {seeds: 8, time_limit: 60, rng_seed: 1}
on_infeasible: max-subtask
