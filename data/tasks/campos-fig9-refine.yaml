# Campos et al. Fig. 9 situation, found among gen-tasks seeds (`modsynth gen-tasks --dof 3
# --points 5 --spheres 6 --radius 0.12 --max-link 1 --seed 39`): six spheres around a
# 3-DoF arm's five targets; one segment cannot be connected until synth adds a via point.
format: 1
name: campos-fig9-refine
catalog: dh
robot:
  dof: {min: 2, max: 4}
link_length: {min: 0.0, max: 1}
targets:
  - position: [0.358180648, 0.272695893, -0.146299995]
  - position: [0.601765693, 0.123018421, -0.646073023]
  - position: [0.287557926, 0.0371489866, -0.221450844]
  - position: [1.1321678, -1.79126561, -0.202878622]
  - position: [-0.65193473, 0.742000182, -0.292208812]
obstacles:
  - {type: sphere, center: [0.447591554, 0.0599343525, -0.181032296], radius: 0.12}
  - {type: sphere, center: [1.18112633, -1.77052786, 0.0491274257], radius: 0.12}
  - {type: sphere, center: [-0.436473261, -0.823021199, -0.0764097331], radius: 0.12}
  - {type: sphere, center: [-0.266324075, -0.654776837, 0.150396468], radius: 0.12}
  - {type: sphere, center: [0.749454908, -0.819559629, 0.157728651], radius: 0.12}
  - {type: sphere, center: [-0.678648386, -0.762567238, -0.0390362603], radius: 0.12}
clearance: 0.02
solver: {seeds: 8, time_limit: 30, rng_seed: 1}
# One design planned per search: with the default three, another local minimum passes
# without via points, and the refinement this task shows is not needed.
planning: {design_attempts: 1}
