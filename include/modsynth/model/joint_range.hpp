#pragma once
// Where a revolute joint may turn. A joint without position limits (HEBI's X-series
// turn without end stops) is bounded at +-2 pi, two turns, as the URDF writes it; a joint
// with limits (a catalog's `position_limits`, the task's `robot.joint_limits`) is
// searched, seeded and planned inside them, less a margin for the URDF's 6-digit
// rounding, so the written limits hold what the search found.
#include <algorithm>
#include <cmath>

#include "modsynth/model/catalog.hpp"

namespace modsynth::model {

/// The bound of a joint without limits, and the largest limits a file may give (rad).
constexpr double kJointSpan = 2.0 * M_PI;
/// How far inside its limits a limited joint is kept (rad): above the 6-digit rounding of
/// any limit within +-2 pi (5e-6 rad).
constexpr double kJointLimitMargin = 1e-4;

/// The full range of a joint without limits.
inline Range unlimitedJointRange() { return {-kJointSpan, kJointSpan}; }

/// Whether `limits` bounds a joint more than an unlimited one is.
inline bool isLimited(const Range& limits) { return limits.min > -kJointSpan || limits.max < kJointSpan; }

/// The limits a joint gets from two sources (its module's and the task's): their overlap.
inline Range meet(const Range& a, const Range& b) { return {std::max(a.min, b.min), std::min(a.max, b.max)}; }

/// Whether `limits` leave a range once the margin is taken off both ends.
inline bool leavesRoom(const Range& limits) { return limits.max - limits.min > 2.0 * kJointLimitMargin; }

/// The range the search and the planner keep a joint in: the limits less the margin,
/// or +-2 pi without limits.
Range searchRange(const Range& limits);

/// Where a start draws a joint's angle: one turn, [-pi, pi], met with its search range
/// (the search range alone when the two do not overlap).
Range drawRange(const Range& limits);

/// How far q lies outside `range` and each of its copies shifted by whole turns
/// (2 pi k): 0 inside one (always, for a range of a turn or more), else the signed
/// distance to the nearer end, positive past an upper end and negative before a lower
/// end, so that its derivative in q is 1.
double turnViolation(double q, const Range& range);

/// The angle q + 2 pi k inside `range` nearest to `near`; when no such angle exists, q
/// moved to the nearer end of the range by turns and clamped.
double inRangeNear(double q, const Range& range, double near);

}  // namespace modsynth::model
