#include "modsynth/results/parts_list.hpp"

#include <cmath>

#include <fmt/format.h>

namespace modsynth::results {

PartsList partsList(const model::Chain& chain, const Eigen::VectorXd& d) {
  PartsList out;
  for (const auto& m : chain.modules) ++out.counts[m];
  for (int i = 0; i < static_cast<int>(chain.modules.size()); ++i) {
    bool link = false;
    LinkPart part;
    part.module = i + 1;
    part.name = chain.modules[i];
    for (const auto& motion : chain.motions) {
      if (motion.module != i) continue;
      if (motion.type == model::MotionType::DesignTranslation) part.extension_mm = 1000.0 * d[motion.variable], link = true;
      if (motion.type == model::MotionType::DesignRotation) part.twist_deg = d[motion.variable] * 180.0 / M_PI, link = true;
    }
    if (link) out.links.push_back(part);
  }
  for (const auto& b : chain.bodies)
    if (!b.is_payload) out.mass_kg += b.mass + (b.mass_variable >= 0 ? b.mass_slope * d[b.mass_variable] : 0.0);
  return out;
}

std::string partsText(const PartsList& parts, const std::string& title) {
  std::string out = title + "\n\nmodules\n";
  for (const auto& [name, n] : parts.counts) out += fmt::format("  {:>3} x {}\n", n, name);
  if (!parts.links.empty()) {
    out += "\nlinks (in the order of the chain)\n";
    for (const auto& l : parts.links)
      out += fmt::format("  module {:>2} {:<20} extension {:8.1f} mm   twist {:7.2f} deg\n", l.module, l.name,
                         l.extension_mm, l.twist_deg);
  }
  out += fmt::format("\ntotal mass {:.3f} kg (without the payload)\n", parts.mass_kg);
  return out;
}

}  // namespace modsynth::results
