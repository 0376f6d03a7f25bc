#pragma once
// The discrete choices of a task: which module sequences (and base placements) to try,
// fewest joints first (Campos et al.'s bounded synthesis).
#include <string>
#include <vector>

#include "modsynth/model/chain_builder.hpp"
#include "modsynth/task/task_spec.hpp"

namespace modsynth::synth {

struct Candidate {
  int dof = 0;
  std::vector<std::string> modules;
  model::ChainOptions chain_options;
  std::string base_label;  ///< e.g. "grid x=0.2 y=0 yaw=90" (empty for a single placement)
};

/// Every candidate of the task, grouped by DoF in increasing order. For `dh` the
/// sequence of n joints is n dh modules. For catalogs with actuators, each joint is an
/// actuator of the alphabet followed by a link (when the alphabet has one), ending in
/// the end effector; actuators are ordered from base to tip by non-increasing
/// continuous torque (the proximal joints carry the distal ones), and the stock limits
/// how many of each may be used. Brackets the alphabet names explicitly may take a
/// link's place between two actuators (each choice that mounts, the all-link one first).
/// A sequence with a module that carries more than its max_carried_mass at every link
/// length is left out. A base grid multiplies every sequence by its placements.
std::vector<Candidate> enumerateCandidates(const task::TaskSpec& task);

/// The chain options of the task for a fixed (non-grid) base.
model::ChainOptions chainOptions(const task::TaskSpec& task);

}  // namespace modsynth::synth
