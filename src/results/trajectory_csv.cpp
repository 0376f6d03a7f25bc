#include "modsynth/results/trajectory_csv.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <iterator>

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
  auto sink = std::back_inserter(out);
  for (std::size_t k = 0; k < rows.q.size(); ++k) {
    fmt::format_to(sink, "{:.9f}", rows.t.at(k));
    auto put = [&](const Eigen::VectorXd& v) {
      for (int j = 0; j < v.size(); ++j) fmt::format_to(sink, ",{:.17g}", v[j]);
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
  const int columns = 1 + joints * (with_derivatives ? 3 : 1);
  TrajectoryRows rows;
  std::vector<double> values;
  const char* p = text.data();
  const char* const end = p + text.size();
  auto lineEnd = [&](const char* from) { return std::find(from, end, '\n'); };
  if (p == end) throw task::InputError(file + ": empty trajectory");
  p = lineEnd(p);  // the header
  int row = 1;
  while (p != end) {
    ++p;  // past the newline
    ++row;
    const char* const stop = lineEnd(p);
    const char* line_end = stop;
    if (line_end != p && line_end[-1] == '\r') --line_end;
    if (line_end == p) {
      p = stop;
      continue;
    }
    values.clear();
    for (const char* cell = p;;) {
      const char* cell_end = std::find(cell, line_end, ',');
      // As strtod did: leading blanks and a '+' are allowed, nothing after the number.
      const char* first = cell;
      while (first != cell_end && (*first == ' ' || *first == '\t')) ++first;
      if (first != cell_end && *first == '+') ++first;
      double v = 0.0;
      const auto [used, ec] = std::from_chars(first, cell_end, v);
      if (ec != std::errc() || used != cell_end || first == cell_end || !std::isfinite(v))
        throw task::InputError(file + ":" + std::to_string(row) + ": column " + std::to_string(values.size() + 1) +
                               ": not a finite number");  // the text is not quoted: it may be any file
      values.push_back(v);
      if (cell_end == line_end) break;
      cell = cell_end + 1;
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
    p = stop;
  }
  return rows;
}

}  // namespace modsynth::results
