#pragma once
// The discrete choices of a task: which module sequences (and base placements) to try,
// fewest joints first (Campos et al.'s bounded synthesis).
#include <optional>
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
/// Throws std::length_error when a level has more than `limit` candidates.
std::vector<Candidate> enumerateCandidates(const task::TaskSpec& task, int limit = task::SolverSettings::kRaceLimit);

/// The numbers of joints the task's search goes through, fewest first (one for a fixed
/// `modules` list).
std::vector<int> candidateLevels(const task::TaskSpec& task);
/// The candidates with `dof` joints, as enumerateCandidates orders them, or nullopt when
/// there are more than `limit` (counted before the mounting and load checks drop any).
std::optional<std::vector<Candidate>> levelCandidates(const task::TaskSpec& task, int dof, int limit);

/// How the search takes level `dof` (solver.search): the candidates it races, or nullopt
/// when the genetic search over sub-assemblies takes it (`auto` past kRaceLimit; a dh
/// search or a fixed module list is always raced).
std::optional<std::vector<Candidate>> racedCandidates(const task::TaskSpec& task, int dof);

/// Throws task::InputError (naming solver.search) when the task asks for the race on a
/// level of more than kRaceMaximum candidates.
void checkRaceFits(const task::TaskSpec& task);

/// The modules a sequence of the task may use: its actuators (strongest first, as the
/// enumeration orders them), its link, the brackets the alphabet names, its end
/// effector (null when the catalog has none of that type).
struct ModuleChoices {
  std::vector<const model::ModuleSpec*> actuators, brackets;
  const model::ModuleSpec* link = nullptr;
  const model::ModuleSpec* tool = nullptr;
  // A Timor module set (every module composed): the base module that starts every
  // sequence, and every tool (a module whose output is an `eef` connector). Its
  // actuators are the modules with joints, its brackets the rigid modules that join them
  // (every one, named or not: they are the set's links), and after each actuator comes
  // one of them or none.
  bool composed = false;
  const model::ModuleSpec* base = nullptr;
  std::vector<const model::ModuleSpec*> tools;
  /// Joints per actuator when every actuator has the same number (0: they differ).
  int joints_per_actuator = 1;
};
ModuleChoices moduleChoices(const task::TaskSpec& task);
/// How many a module's stock allows in one sequence (`otherwise` when not stocked).
int inStock(const task::TaskSpec& task, const std::string& name, int otherwise);
/// Base placements: one, or every point of the grid (yaw, then x, then y).
int placementCount(const task::TaskSpec& task);
/// The candidate of `modules` at placement `placement`.
Candidate placedCandidate(const task::TaskSpec& task, int dof, const std::vector<std::string>& modules, int placement);
/// Whether a module of the sequence carries more than its max_carried_mass at every link
/// length (the task's limits met with the catalog's).
bool overloaded(const task::TaskSpec& task, const std::vector<std::string>& modules);

/// The chain options of the task for a fixed (non-grid) base.
model::ChainOptions chainOptions(const task::TaskSpec& task);

}  // namespace modsynth::synth
