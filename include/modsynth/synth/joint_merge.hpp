#pragma once
// Joint elimination's merge (Whitman & Choset, Algorithm 1, lines 18-21): joints j and
// j + 1 become one when the segment between them is taken out, and the merged joint
// turns by theta_j + theta_{j+1}. In module terms: for dh, module j (whose offset, link
// and twist are that segment) goes, and the merged joint keeps module j + 1's link; for
// actuators, the modules between the two actuators go, and the stronger actuator (by
// continuous torque, so torques still fit) takes both places. The merged arm is seeded
// with every other design value of the arm it came from.
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "modsynth/model/catalog.hpp"
#include "modsynth/model/chain.hpp"

namespace modsynth::synth {

struct MergedModules {
  std::vector<std::string> modules;
  std::vector<int> origin;  ///< per merged module: its index in the original sequence
};

/// The sequence with joints `j` and `j + 1` (0-based) of `chain` merged; nullopt when
/// the result would not mount (the interface rule) or j is out of range.
std::optional<MergedModules> mergeJoints(const model::Catalog& catalog, const model::Chain& chain, int j);

/// The design vector of `to` taken from `d` of `from`: each variable from the variable
/// of the same kind (`.length`, `.twist`, `base.x`, ...) of the module it came from
/// (`origin`), clamped to its bounds; the midpoint where there is none.
Eigen::VectorXd carryDesign(const model::Chain& from, const Eigen::VectorXd& d, const model::Chain& to,
                            const std::vector<int>& origin);

/// q with q_j + q_{j+1} at j and q_{j+1} left out.
Eigen::VectorXd mergeAngles(const Eigen::VectorXd& q, int j);

}  // namespace modsynth::synth
