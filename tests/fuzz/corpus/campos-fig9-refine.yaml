# Campos et al. Fig. 9 situation, found among gen-tasks seeds: six spheres around a
# 3-DoF arm's five targets; one segment cannot be connected until synth adds a via point.
format: 1
name: campos-fig9-refine
catalog: dh
robot:
  dof: {min: 2, max: 4}
link_length: {min: 0.0, max: 1}
targets:
  - position: [0.279802054, 0.41085852, -0.050038443]
  - position: [0.583066322, 0.429413137, -0.195627124]
  - position: [-0.486877638, -0.149881847, -0.082349006]
  - position: [0.477955771, -0.110266982, 0.718100233]
  - position: [-0.132049442, -0.176096168, -0.415119961]
obstacles:
  - {type: sphere, center: [0.738601695, 0.485739076, -0.362017813], radius: 0.12}
  - {type: sphere, center: [0.891578392, 0.411168458, 0.245487953], radius: 0.12}
  - {type: sphere, center: [-0.191467523, 0.317119402, -0.102465964], radius: 0.12}
  - {type: sphere, center: [-0.0501782035, 0.791091069, 0.174607321], radius: 0.12}
  - {type: sphere, center: [-0.17133636, -0.322107164, -0.391607259], radius: 0.12}
  - {type: sphere, center: [0.301866804, 0.702419587, 0.185407688], radius: 0.12}
clearance: 0.02
solver: {seeds: 8, time_limit: 30, rng_seed: 1}
