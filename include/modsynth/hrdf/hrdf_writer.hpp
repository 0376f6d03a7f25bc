#pragma once
// A design as HEBI Robot Description Format (HebiRobotics/hebi-hrdf, FORMAT.md 1.6.0):
// the robot element with the base frame (`trans`, `rot`), then one element per module
// in chain order with HEBI's element and type names: actuators, links (type X5, with
// extension, twist and the input/output interfaces), brackets, and the end effector.
// HEBI's own tools (hebi-py, Scope) read it; their forward kinematics agree with the
// chain's (tests/hebi/hebi_fk_check.py).
#include <optional>
#include <string>

#include <Eigen/Core>

#include "modsynth/model/catalog.hpp"
#include "modsynth/model/chain.hpp"

namespace modsynth::hrdf {

/// The HRDF text of `chain` at design vector `d`, or nullopt when some module has no
/// HRDF element (a catalog other than hebi-x). `description` goes into the robot element.
std::optional<std::string> hrdfText(const model::Catalog& catalog, const model::Chain& chain, const Eigen::VectorXd& d,
                                    const std::string& description);

}  // namespace modsynth::hrdf
