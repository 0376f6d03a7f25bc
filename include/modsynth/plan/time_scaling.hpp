#pragma once
// Timing a joint path so that a controller can follow it. The path is the piecewise-
// linear one the planner verified; the arm comes to rest at every vertex, so the timed
// motion never leaves it (the planner keeps the vertices few: no spline smoothing). Each straight piece runs the minimum-jerk profile
//   s(tau) = 10 tau^3 - 15 tau^4 + 6 tau^5,  tau = t / T in [0, 1],
// which starts and ends with zero velocity and acceleration (smooth starts and stops)
// and peaks at 1.875 L / T in velocity and 10 / sqrt(3) L / T^2 in acceleration for a
// joint that moves by L; T is the shortest time that keeps every joint within both
// limits (less a small margin, so the rounded file stays inside them too).
#include <vector>

#include <Eigen/Core>

#include "modsynth/model/catalog.hpp"
#include "modsynth/model/chain.hpp"

namespace modsynth::plan {

struct JointLimits {
  Eigen::VectorXd speed;         ///< rad/s, > 0
  Eigen::VectorXd acceleration;  ///< rad/s^2, > 0
};

/// The timing plans for this fraction of each limit.
constexpr double kLimitMargin = 0.999;

/// The chain's speed and acceleration limits, with the model's defaults where it has
/// none (model::kDefaultMaxSpeed, kDefaultMaxAcceleration).
JointLimits jointLimits(const model::Chain& chain);

/// Rows of a timed trajectory: time, position, velocity and acceleration of each joint.
struct TimedPath {
  std::vector<double> t;
  std::vector<Eigen::VectorXd> q, qd, qdd;
  std::vector<int> vertex_row;  ///< the row of each input vertex

  double duration() const { return t.empty() ? 0.0 : t.back(); }
};

/// Times `vertices` (joint angles, one path) under `limits`, at rest at every vertex,
/// with rows at most `max_row_interval` seconds apart. A vertex's row holds exactly that
/// vertex; repeated vertices share one row.
TimedPath timePath(const std::vector<Eigen::VectorXd>& vertices, const JointLimits& limits,
                   double max_row_interval = 0.02);

/// The minimum-jerk profile and its first two derivatives with respect to tau.
double minimumJerk(double tau);
double minimumJerkRate(double tau);
double minimumJerkCurvature(double tau);

}  // namespace modsynth::plan
