#include "modsynth/results/trajectory_csv.hpp"

#include <cmath>
#include <sstream>

#include <fmt/format.h>

#include "modsynth/task/input_error.hpp"

namespace modsynth::results {

std::string trajectoryCsv(const std::vector<std::string>& joint_names, const std::vector<Eigen::VectorXd>& states,
                          const std::vector<double>& times) {
  std::string out = "t";
  for (const auto& j : joint_names) out += "," + j;
  out += "\n";
  for (std::size_t k = 0; k < states.size(); ++k) {
    out += fmt::format("{:.6f}", times.at(k));
    for (int j = 0; j < states[k].size(); ++j) out += fmt::format(",{:.17g}", states[k][j]);
    out += "\n";
  }
  return out;
}

std::vector<Eigen::VectorXd> parseTrajectoryCsv(const std::string& text, const std::string& file, int joints) {
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line)) throw task::InputError(file + ": empty trajectory");
  std::vector<Eigen::VectorXd> states;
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
    if (static_cast<int>(values.size()) != joints + 1)
      throw task::InputError(file + ":" + std::to_string(row) + ": expected " + std::to_string(joints + 1) +
                             " columns, got " + std::to_string(values.size()));
    states.push_back(Eigen::Map<const Eigen::VectorXd>(values.data() + 1, joints));
  }
  return states;
}

}  // namespace modsynth::results
