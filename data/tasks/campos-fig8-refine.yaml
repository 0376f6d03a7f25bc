# Campos et al. Fig. 8 situation, found among gen-tasks seeds: two spheres split the
# collision-free workspace of the first design, so the trajectory between the two
# targets cannot be planned; synth adds via points and re-synthesizes until it can.
format: 1
name: campos-fig8-refine
catalog: dh
robot:
  dof: {min: 2, max: 4}
link_length: {min: 0.0, max: 1}
targets:
  - position: [0.230671588, -0.477977168, 0.114466772]
  - position: [0.604748861, 0.323857092, 0.172710848]
obstacles:
  - {type: sphere, center: [-0.170994178, 0.329832486, -0.0800259943], radius: 0.2}
  - {type: sphere, center: [0.0898034244, 0.236943017, -0.0547155581], radius: 0.2}
clearance: 0.02
# rng_seed 21: the search's first design is walled in; with most seeds an arm whose
# trajectory plans directly comes first (no refinement to show). Of seeds 1-30 only 21
# refines since the NLP's re-solves start warm (4 did before).
solver: {seeds: 8, time_limit: 30, rng_seed: 21}
# One design planned per search: with the default three, another local minimum passes
# without via points, and the refinement this task shows is not needed.
planning: {design_attempts: 1}
