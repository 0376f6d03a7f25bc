#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

#include <fmt/format.h>

#include "modsynth/io/result_files.hpp"

namespace modsynth::io {

std::string trajectoryCsv(const model::Chain& chain, const std::vector<Eigen::VectorXd>& states,
                          const std::vector<double>& times) {
  std::string out = "t";
  for (const auto& j : chain.joints) out += "," + j.name;
  out += "\n";
  for (std::size_t k = 0; k < states.size(); ++k) {
    out += fmt::format("{:.6f}", times.at(k));
    for (int j = 0; j < states[k].size(); ++j) out += fmt::format(",{:.17g}", states[k][j]);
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
