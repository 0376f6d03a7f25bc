#pragma once
// The check of a timed trajectory from its rows alone: times increase, the arm is at
// rest at both ends, and no joint exceeds its speed or acceleration limit (or leaves its
// position limits) at a row or between rows. Between two rows a joint follows the quintic that matches position,
// velocity and acceleration at both (how HEBI's trajectory generator, and most others,
// join such waypoints), sampled at kSamplesBetweenRows points.
#include <string>
#include <vector>

#include <Eigen/Core>

namespace modsynth::verify {

constexpr int kSamplesBetweenRows = 64;

struct MotionVerdict {
  double max_speed_ratio = 0.0;         ///< max |qd_j| / speed_j
  double max_acceleration_ratio = 0.0;  ///< max |qdd_j| / acceleration_j
  double max_limit_excess = 0.0;        ///< rad: farthest position outside a joint's limits
  bool ok = false;
  std::string why;  ///< the first problem found, empty when ok
};

/// One row interval of one joint: the quintic through (p0, v0, a0) at 0 and (p1, v1, a1)
/// at h, evaluated at s in [0, h]: position, velocity, acceleration.
Eigen::Vector3d quinticHermite(double p0, double v0, double a0, double p1, double v1, double a1, double h, double s);

/// With `lower` and `upper` (per joint; empty: none), every position at a row and
/// between rows must also lie within them.
MotionVerdict checkMotion(const std::vector<double>& t, const std::vector<Eigen::VectorXd>& q,
                          const std::vector<Eigen::VectorXd>& qd, const std::vector<Eigen::VectorXd>& qdd,
                          const Eigen::VectorXd& speed, const Eigen::VectorXd& acceleration,
                          const Eigen::VectorXd& lower = Eigen::VectorXd(),
                          const Eigen::VectorXd& upper = Eigen::VectorXd());

}  // namespace modsynth::verify
