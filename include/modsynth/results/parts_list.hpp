#pragma once
// What to take from the shelf to build a design: how many of each module, every link's
// extension and twist, and the total mass (docs/RESULT_FORMAT.md, "parts").
#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "modsynth/model/catalog.hpp"
#include "modsynth/model/chain.hpp"

namespace modsynth::results {

struct LinkPart {
  int module = 0;  ///< 1-based position in the module sequence
  std::string name;
  double extension_mm = 0.0;
  double twist_deg = 0.0;
};

struct PartsList {
  std::map<std::string, int> counts;  ///< module name -> how many
  std::vector<LinkPart> links;
  double mass_kg = 0.0;  ///< every module (links at their extension); not the payload
};

PartsList partsList(const model::Chain& chain, const Eigen::VectorXd& d);

/// design_K_parts.txt: the list for a person at a workbench.
std::string partsText(const PartsList& parts, const std::string& title);

}  // namespace modsynth::results
