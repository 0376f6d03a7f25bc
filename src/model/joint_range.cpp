#include "modsynth/model/joint_range.hpp"

#include <algorithm>

namespace modsynth::model {

namespace {
constexpr double kTurn = 2.0 * M_PI;
}

Range searchRange(const Range& limits) {
  if (!isLimited(limits)) return unlimitedJointRange();
  return {limits.min + kJointLimitMargin, limits.max - kJointLimitMargin};
}

Range drawRange(const Range& limits) {
  const Range r = searchRange(limits);
  const Range turn{std::max(r.min, -M_PI), std::min(r.max, M_PI)};
  return turn.max > turn.min ? turn : r;
}

double turnViolation(double q, const Range& range) {
  const double width = range.max - range.min;
  if (width >= kTurn) return 0.0;  // every angle has a turn inside
  // u: q's offset above the lower end, in [0, 2 pi).
  double u = std::fmod(q - range.min, kTurn);
  if (u < 0.0) u += kTurn;
  if (u <= width) return 0.0;
  return (u - width <= kTurn - u) ? u - width : u - kTurn;
}

double inRangeNear(double q, const Range& range, double near) {
  // The copies of q inside the range: q + 2 pi k for k in [k_lo, k_hi].
  const double k_lo = std::ceil((range.min - q) / kTurn), k_hi = std::floor((range.max - q) / kTurn);
  if (k_lo <= k_hi) {
    const double k = std::clamp(std::round((near - q) / kTurn), k_lo, k_hi);
    return std::clamp(q + kTurn * k, range.min, range.max);
  }
  const double v = turnViolation(q, range);
  return v > 0.0 ? range.max : range.min;
}

}  // namespace modsynth::model
