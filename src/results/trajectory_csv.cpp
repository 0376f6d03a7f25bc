#include "modsynth/results/trajectory_csv.hpp"

#include <cmath>
#include <sstream>

#include <fmt/format.h>

#include "modsynth/task/input_error.hpp"

namespace modsynth::results {
namespace {

std::string rowsCsv(const std::vector<std::string>& names, const TrajectoryRows& rows, bool with_derivatives) {
  std::string out = "t";
  for (const auto& j : names) out += "," + j;
  if (with_derivatives) {
    for (const auto& j : names) out += "," + j + "_vel";
    for (const auto& j : names) out += "," + j + "_acc";
  }
  out += "\n";
  for (std::size_t k = 0; k < rows.q.size(); ++k) {
    out += fmt::format("{:.9f}", rows.t.at(k));
    auto put = [&](const Eigen::VectorXd& v) {
      for (int j = 0; j < v.size(); ++j) out += fmt::format(",{:.17g}", v[j]);
    };
    put(rows.q[k]);
    if (with_derivatives) {
      put(rows.qd.at(k));
      put(rows.qdd.at(k));
    }
    out += "\n";
  }
  return out;
}

}  // namespace

std::string trajectoryCsv(const std::vector<std::string>& joint_names, const TrajectoryRows& rows) {
  return rowsCsv(joint_names, rows, false);
}

std::string motionCsv(const std::vector<std::string>& joint_names, const TrajectoryRows& rows) {
  return rowsCsv(joint_names, rows, true);
}

TrajectoryRows parseTrajectoryCsv(const std::string& text, const std::string& file, int joints,
                                  bool with_derivatives) {
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line)) throw task::InputError(file + ": empty trajectory");
  const int columns = 1 + joints * (with_derivatives ? 3 : 1);
  TrajectoryRows rows;
  int row = 1;
  while (std::getline(in, line)) {
    ++row;
    if (line.empty()) continue;
    std::stringstream ss(line);
    std::string cell;
    std::vector<double> values;
    while (std::getline(ss, cell, ',')) {
      std::size_t used = 0;
      double v = 0.0;
      try {
        v = std::stod(cell, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != cell.size() || !std::isfinite(v))
        throw task::InputError(file + ":" + std::to_string(row) + ": not a finite number: '" + cell + "'");
      values.push_back(v);
    }
    if (static_cast<int>(values.size()) != columns)
      throw task::InputError(file + ":" + std::to_string(row) + ": expected " + std::to_string(columns) +
                             " columns, got " + std::to_string(values.size()));
    rows.t.push_back(values[0]);
    rows.q.push_back(Eigen::Map<const Eigen::VectorXd>(values.data() + 1, joints));
    if (with_derivatives) {
      rows.qd.push_back(Eigen::Map<const Eigen::VectorXd>(values.data() + 1 + joints, joints));
      rows.qdd.push_back(Eigen::Map<const Eigen::VectorXd>(values.data() + 1 + 2 * joints, joints));
    }
  }
  return rows;
}

}  // namespace modsynth::results
