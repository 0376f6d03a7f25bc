#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

#include <fmt/format.h>

#include "modsynth/io/result_files.hpp"

namespace modsynth::io {

std::string trajectoryCsv(const synth::Design& design) {
  const auto& joints = design.chain.joints;
  std::string out = "t";
  for (const auto& j : joints) out += "," + j.name;
  out += "\n";
  double t = 0.0;
  for (std::size_t k = 0; k < design.waypoints.size(); ++k) {
    if (k > 0) {
      // Each segment takes as long as its slowest joint needs at its speed limit
      // (1 rad/s where the catalog gives none).
      double dt = 0.0;
      for (std::size_t j = 0; j < joints.size(); ++j) {
        const double v = joints[j].max_speed > 0.0 ? joints[j].max_speed : 1.0;
        dt = std::max(dt, std::abs(design.waypoints[k][j] - design.waypoints[k - 1][j]) / v);
      }
      t += dt;
    }
    out += fmt::format("{:.6f}", t);
    for (int j = 0; j < design.waypoints[k].size(); ++j) out += fmt::format(",{:.17g}", design.waypoints[k][j]);
    out += "\n";
  }
  return out;
}

void writeFileAtomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary);
    if (!f) throw std::runtime_error(path + ": cannot write");
    f << text;
    if (!f) throw std::runtime_error(path + ": write failed");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) throw std::runtime_error(path + ": cannot rename into place");
}

}  // namespace modsynth::io
