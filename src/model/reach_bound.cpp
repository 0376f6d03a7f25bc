#include "modsynth/model/reach_bound.hpp"

#include <algorithm>
#include <cmath>

namespace modsynth::model {

double ReachBound::baseDistance(const Eigen::Vector3d& p) const {
  return (p - p.cwiseMax(lo).cwiseMin(hi)).norm();
}

namespace {

// How far a motion can carry what follows it: a fixed translation's length, a design
// translation's largest bound.
double motionLength(const Chain& chain, const Motion& m) {
  if (m.type == MotionType::Fixed) return m.translation.norm();
  if (m.type == MotionType::DesignTranslation) {
    const DesignVariable& v = chain.design[m.variable];
    return std::max(std::abs(v.lower), std::abs(v.upper));
  }
  return 0.0;
}

}  // namespace

double moduleReach(const Chain& chain, int module) {
  double out = 0.0;
  for (const Motion& m : chain.motions)
    if (m.module == module) out += motionLength(chain, m);
  return out;
}

ReachBound reachBound(const Chain& chain) {
  ReachBound b;
  // The base's motions (module -1, before the first module) place the base point: fixed
  // translations, or design translations along world axes within their bounds. A fixed
  // rotation there turns what follows, not the base point (the builder adds it last).
  bool in_base = true;
  for (const Motion& m : chain.motions) {
    in_base = in_base && m.module < 0;
    if (in_base && m.type == MotionType::Fixed) b.lo += m.translation, b.hi += m.translation;
    if (in_base && m.type == MotionType::DesignTranslation) {
      const DesignVariable& v = chain.design[m.variable];
      b.lo[m.axis] += v.lower, b.hi[m.axis] += v.upper;
    }
    if (!in_base) b.radius += motionLength(chain, m);
  }
  return b;
}

}  // namespace modsynth::model
