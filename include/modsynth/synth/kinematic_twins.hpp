#pragma once
// Candidates that are one arm to the kinematics: their sequences differ only in
// actuators of one housing (HEBI's X5-1, X5-4 and X5-9 share the output offset, the box,
// the interfaces and the end stops, not the mass or the torque). Every row of the search
// but the torque and load rows is the same for all of them, so one search of those rows
// (a screen) speaks for every member of the class (candidate_search.cpp).
#include <optional>
#include <vector>

#include "modsynth/model/catalog.hpp"
#include "modsynth/model/chain.hpp"
#include "modsynth/scene/scene.hpp"
#include "modsynth/synth/candidates.hpp"
#include "modsynth/synth/design.hpp"

namespace modsynth::synth {

/// The candidates of one kinematic class: indices into the level's list, in its order.
using TwinClass = std::vector<int>;

/// `candidates` grouped into kinematic classes (the same base placement, and the same
/// modules once each actuator is named by the first actuator of the catalog with its
/// housing); the classes in the order of their first members.
std::vector<TwinClass> kinematicClasses(const model::Catalog& catalog, const std::vector<Candidate>& candidates);

/// `chain` without its torque limits and load limits: the rows its class shares.
void dropTorqueAndLoadLimits(model::Chain& chain);

/// A design found on a screen's chain made again on its candidate's own chain, with the
/// torque and load rows the screen left out: the targets it reaches there, and the
/// limits its files must carry. Empty when it reaches none there.
std::optional<Design> onOwnChain(const task::TaskSpec& task, const scene::Scene& scene, const Design& found);

}  // namespace modsynth::synth
