#pragma once
// A task of twelve 2-joint HEBI candidates, three module pairs (X5-9 X5-9, X5-9 X5-4,
// X5-4 X5-4) on four base placements, for the tests of the candidate loop.
namespace modsynth::synth {

inline const char* const kTwelveCandidates = R"(format: 1
catalog: hebi-x
robot: {dof: {min: 2, max: 2}, alphabet: [X5-4, X5-9, link, end-effector]}
base: {grid: {x: [0.0, 0.1, 0.2, 0.3], y: [0.0], yaw_deg: [0]}}
targets:
  - position: [0.3, 0.1, 0.2]
solver: {seeds: 8, rng_seed: 1}
)";

}  // namespace modsynth::synth
