#pragma once
// The trajectory files of a design, one row per time sample:
//   design_K_trajectory.csv  header `t,<joint names>`: time (s) and joint angles (rad);
//   design_K_motion.csv      header `t,<joint names>,<name>_vel...,<name>_acc...`: the
//                            same rows with each joint's velocity (rad/s) and
//                            acceleration (rad/s^2), for a controller that takes all three.
// Times have 9 decimals, other values 17 significant digits (a read gives the same
// doubles back). The first file keeps to its published header, which readers take as
// time and positions only; the second carries the derivatives.
#include <string>
#include <vector>

#include <Eigen/Core>

namespace modsynth::results {

struct TrajectoryRows {
  std::vector<double> t;
  std::vector<Eigen::VectorXd> q, qd, qdd;  ///< qd, qdd empty when read from the positions file
};

std::string trajectoryCsv(const std::vector<std::string>& joint_names, const TrajectoryRows& rows);
std::string motionCsv(const std::vector<std::string>& joint_names, const TrajectoryRows& rows);

/// Reads a file of either kind for `joints` joints (`with_derivatives`: the motion
/// file); `file` names it in messages. Throws task::InputError naming the file and row.
TrajectoryRows parseTrajectoryCsv(const std::string& text, const std::string& file, int joints,
                                  bool with_derivatives = false);

}  // namespace modsynth::results
