#pragma once
// design_K_trajectory.csv: header `t,<joint names>`, one row per state, times in seconds
// (6 decimals) and joint angles in radians (17 significant digits: a read gives the
// same doubles back).
#include <string>
#include <vector>

#include <Eigen/Core>

namespace modsynth::results {

std::string trajectoryCsv(const std::vector<std::string>& joint_names, const std::vector<Eigen::VectorXd>& states,
                          const std::vector<double>& times);

/// The joint columns of CSV text with `joints` joints; `file` names it in messages.
/// Throws task::InputError naming the file and row.
std::vector<Eigen::VectorXd> parseTrajectoryCsv(const std::string& text, const std::string& file, int joints);

}  // namespace modsynth::results
