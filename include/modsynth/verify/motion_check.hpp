#pragma once
// The check of a timed trajectory from its rows alone: times increase, the arm is at
// rest (zero velocity) at both ends, and no joint exceeds its speed, acceleration or
// (with a torque model) inverse-dynamics torque limit, or leaves its position limits,
// at a row or between rows; where the arm stops (a row at rest) it must hold itself
// there, within its torque limits. Between two rows a joint follows the cubic that matches
// position and velocity at both (exact for a motion of constant acceleration between
// rows, as modsynth writes), sampled at kSamplesBetweenRows points (torques at
// the points that cut it into kTorqueSamplesBetweenRows equal parts, the next row's
// left limit among them: the acceleration that arrives there). A row's own
// acceleration column is the one it starts with.
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace modsynth::verify {

constexpr int kSamplesBetweenRows = 64;
constexpr int kTorqueSamplesBetweenRows = 2;

/// Joint torques (N m) for (q, dq, ddq).
using TorqueFn = std::function<Eigen::VectorXd(const Eigen::VectorXd&, const Eigen::VectorXd&, const Eigen::VectorXd&)>;

struct MotionVerdict {
  double max_speed_ratio = 0.0;         ///< max |qd_j| / speed_j
  double max_acceleration_ratio = 0.0;  ///< max |qdd_j| / acceleration_j
  double max_limit_excess = 0.0;        ///< rad: farthest position outside a joint's limits
  double max_torque_ratio = 0.0;        ///< max |tau_j| / torque_j (inverse dynamics); 0 without a model
  int max_torque_joint = -1;            ///< 0-based joint of that maximum, -1 without one
  double max_torque_time = 0.0;         ///< s: when
  bool ok = false;
  std::string why;  ///< the first problem found, empty when ok
};

/// One row interval of one joint: the cubic through (p0, v0) at 0 and (p1, v1) at h,
/// evaluated at s in [0, h]: position, velocity, acceleration.
Eigen::Vector3d cubicHermite(double p0, double v0, double p1, double v1, double h, double s);

struct MotionLimits {
  Eigen::VectorXd speed, acceleration;  ///< per joint, > 0
  Eigen::VectorXd lower, upper;         ///< position limits per joint; empty: none
  Eigen::VectorXd torque;               ///< per joint (<= 0: none); empty: no torque check
  TorqueFn torques;                     ///< needed with `torque`
};

MotionVerdict checkMotion(const std::vector<double>& t, const std::vector<Eigen::VectorXd>& q,
                          const std::vector<Eigen::VectorXd>& qd, const std::vector<Eigen::VectorXd>& qdd,
                          const MotionLimits& limits);

}  // namespace modsynth::verify
