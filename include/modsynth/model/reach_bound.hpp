#pragma once
// Where a chain's tool can possibly be: within `radius` of a base point in the box
// [lo, hi]. The radius is the sum of every translation after the base (fixed ones, and
// design translations at their largest bound): no joint or design variable can carry
// the tool farther. A target outside this ball is out of the chain's reach, proved.
#include <Eigen/Core>

#include "modsynth/model/chain.hpp"

namespace modsynth::model {

struct ReachBound {
  Eigen::Vector3d lo = Eigen::Vector3d::Zero(), hi = Eigen::Vector3d::Zero();  ///< base points
  double radius = 0.0;
  /// Distance from p to the nearest base point.
  double baseDistance(const Eigen::Vector3d& p) const;
};

ReachBound reachBound(const Chain& chain);

/// The part of reachBound's radius that module `module` of the chain adds (the
/// builder's motions of a module depend on that module alone).
double moduleReach(const Chain& chain, int module);

}  // namespace modsynth::model
