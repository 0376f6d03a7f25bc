#include "modsynth/model/catalog.hpp"

namespace modsynth::model {

const char* to_string(ModuleType type) {
  switch (type) {
    case ModuleType::DhModule: return "dh-module";
    case ModuleType::Actuator: return "actuator";
    case ModuleType::Link: return "link";
    case ModuleType::Bracket: return "bracket";
    case ModuleType::EndEffector: return "end-effector";
  }
  return "?";
}

const ModuleSpec* Catalog::find(const std::string& module_name) const {
  for (const auto& m : modules)
    if (m.name == module_name) return &m;
  return nullptr;
}

}  // namespace modsynth::model
