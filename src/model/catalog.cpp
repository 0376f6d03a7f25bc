#include "modsynth/model/catalog.hpp"

#include <algorithm>

namespace modsynth::model {

const char* to_string(ModuleType type) {
  switch (type) {
    case ModuleType::DhModule: return "dh-module";
    case ModuleType::Actuator: return "actuator";
    case ModuleType::Link: return "link";
    case ModuleType::Bracket: return "bracket";
    case ModuleType::EndEffector: return "end-effector";
    case ModuleType::Composed: return "composed";
  }
  return "?";
}

double ComposedJoint::torqueBudget() const {
  return std::max(0.0, peak_torque - friction_coulomb - friction_viscous * max_speed);
}

int ModuleSpec::numJoints() const {
  if (type == ModuleType::Actuator || type == ModuleType::DhModule) return 1;
  return static_cast<int>(std::count_if(steps.begin(), steps.end(),
                                        [](const ComposedStep& s) { return s.kind == ComposedStep::Kind::Joint; }));
}

const ModuleSpec* Catalog::find(const std::string& module_name) const {
  for (const auto& m : modules)
    if (m.name == module_name) return &m;
  return nullptr;
}

}  // namespace modsynth::model
