#include "modsynth/model/reach_bound.hpp"

#include <algorithm>
#include <cmath>

namespace modsynth::model {

double ReachBound::baseDistance(const Eigen::Vector3d& p) const {
  return (p - p.cwiseMax(lo).cwiseMin(hi)).norm();
}

ReachBound reachBound(const Chain& chain) {
  ReachBound b;
  // The base's motions (module -1, before the first module) place the base point: fixed
  // translations, or design translations along world axes within their bounds. A fixed
  // rotation there turns what follows, not the base point (the builder adds it last).
  bool in_base = true;
  for (const Motion& m : chain.motions) {
    in_base = in_base && m.module < 0;
    double length = 0.0;
    if (m.type == MotionType::Fixed) {
      length = m.translation.norm();
      if (in_base) b.lo += m.translation, b.hi += m.translation;
    } else if (m.type == MotionType::DesignTranslation) {
      const DesignVariable& v = chain.design[m.variable];
      length = std::max(std::abs(v.lower), std::abs(v.upper));
      if (in_base) b.lo[m.axis] += v.lower, b.hi[m.axis] += v.upper;
    }
    if (!in_base) b.radius += length;
  }
  return b;
}

}  // namespace modsynth::model
