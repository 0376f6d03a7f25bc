# Campos et al. Fig. 8 situation, found among gen-tasks seeds (gen-3dof-2pt-2sph-r0.2,
# seed 72): two spheres lie between the two targets, and the straight motion of the
# first design found between them passes through one; synth adds via points and
# re-synthesizes until the trajectory plans. It needs refinement for each of rng
# seeds 1-10 (the previous example did for 1 seed in 30).
format: 1
name: campos-fig8-refine
catalog: dh
robot:
  dof: {min: 2, max: 4}
link_length: {min: 0.0, max: 1}
targets:
  - position: [0.00748209489, -0.289917662, -0.0865487569]
  - position: [-1.63180109, -0.333906484, 0.168519819]
obstacles:
  - {type: sphere, center: [-0.587624326, -0.376253346, 0.078292263], radius: 0.2}
  - {type: sphere, center: [-0.840240151, 0.0747700123, -0.0931399833], radius: 0.2}
clearance: 0.02
solver: {seeds: 8, time_limit: 30, rng_seed: 1}
