#pragma once
// Timing a joint path so that the arm can follow it. The path is the piecewise-linear
// one the planner verified; the arm comes to rest at every vertex, so the timed motion
// never leaves it. Each straight piece q(s) = a + s (b - a), s in [0, 1], is timed
// time-optimally under every joint's speed, acceleration and (with a torque model)
// inverse-dynamics torque limit, by a time-optimal path parameterization of the TOPP-RA
// kind (Pham & Pham 2018): on a grid of s, with x = ds/dt^2 and u = d2s/dt2 constant on
// each grid interval, the torque is a(s) u + b(s) x + c(s); a backward pass finds the
// set of x from which the end is still reachable at rest, a forward pass takes the
// largest u that stays in those sets. The limits are held at both ends of every grid
// interval (collocation). The motion between two grid points is one of constant
// acceleration, so every row of the written files lies on it exactly.
#include <functional>
#include <stdexcept>
#include <vector>

#include <Eigen/Core>

#include "modsynth/model/catalog.hpp"
#include "modsynth/model/chain.hpp"
#include "modsynth/task/limits.hpp"

namespace modsynth::plan {

struct JointLimits {
  Eigen::VectorXd speed;         ///< rad/s, > 0
  Eigen::VectorXd acceleration;  ///< rad/s^2, > 0
  Eigen::VectorXd torque;        ///< N m, > 0, or <= 0 for a joint without a torque limit; empty: none
};

/// The timing plans for this fraction of the speed and acceleration limits.
constexpr double kLimitMargin = 0.999;
/// ... and for this fraction of the torque limits: a controller that follows the motion
/// needs some torque beyond the motion's own to correct its errors.
constexpr double kTorqueMargin = 0.98;
/// Grid points are at most this far apart in every joint (rad).
constexpr double kGridStep = 0.01;
/// rad: vertices closer than this in every joint are one vertex (one row): a piece that
/// short would last nanoseconds, below what a file's times and positions resolve.
constexpr double kSameVertex = 1e-9;

/// The chain's speed and acceleration limits, with the model's defaults where it has
/// none (model::kDefaultMaxSpeed, kDefaultMaxAcceleration), and as torque limits its
/// joints' continuous torques, or with `peak` their peak torques (where a module gives
/// one): the URDF's effort either way.
JointLimits jointLimits(const model::Chain& chain, bool peak = false);

/// Joint torques for (q, dq, ddq): the arm's inverse dynamics.
using TorqueModel = std::function<Eigen::VectorXd(const Eigen::VectorXd&, const Eigen::VectorXd&, const Eigen::VectorXd&)>;

/// Rows of a timed trajectory: time, position, velocity and acceleration of each joint.
/// A row's acceleration is the one that holds from it to the next row (the last row's
/// is zero), so the rows are exact samples of a motion of piecewise-constant
/// acceleration, which a cubic through two rows' positions and velocities reproduces.
struct TimedPath {
  std::vector<double> t;
  std::vector<Eigen::VectorXd> q, qd, qdd;
  std::vector<int> vertex_row;  ///< the row of each input vertex
  /// Pieces (index k: vertex k to k + 1) whose torque limits no timing can hold (the
  /// static torque alone is over them somewhere): timed under speed and acceleration
  /// limits only.
  std::vector<int> torque_infeasible;
  double seconds = 0.0;  ///< wall time the timing took (a figure, never a budget)

  double duration() const { return t.empty() ? 0.0 : t.back(); }
};

/// A timing that would need more rows than allowed (thrown before any row is made).
struct MotionTooLong : std::length_error {
  MotionTooLong(double rows_needed, double seconds_needed, int max_rows);
  double rows, seconds;
};

/// Times `vertices` (joint angles, one path) under `limits` (torque limits only with a
/// `torque` model), at rest at every vertex, with rows at most `max_row_interval`
/// seconds apart. A vertex's row holds exactly that vertex; repeated vertices (within
/// kSameVertex) share one row. More than `max_rows` rows throw MotionTooLong.
TimedPath timePath(const std::vector<Eigen::VectorXd>& vertices, const JointLimits& limits,
                   const TorqueModel& torque = nullptr, double max_row_interval = 0.02,
                   int max_rows = task::Limits::motion_rows);

}  // namespace modsynth::plan
