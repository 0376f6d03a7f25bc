#include "modsynth/synth/kinematic_twins.hpp"

#include <map>
#include <string>

#include "modsynth/constraints/waypoint_model.hpp"
#include "modsynth/model/chain_builder.hpp"
#include "modsynth/synth/design_problem.hpp"

namespace modsynth::synth {
namespace {

// What the kinematic rows see of an actuator: where its output is, what it mounts to,
// the box that must keep clear, its end stops.
bool sameHousing(const model::ModuleSpec& a, const model::ModuleSpec& b) {
  return a.interface_in == b.interface_in && a.interface_out == b.interface_out && a.offset == b.offset &&
         a.box_size == b.box_size && a.box_center == b.box_center && a.position_limits.min == b.position_limits.min &&
         a.position_limits.max == b.position_limits.max;
}

// The first actuator of the catalog with the housing of `name` (itself for any other module).
const std::string& housingName(const model::Catalog& catalog, const std::string& name) {
  const model::ModuleSpec* spec = catalog.find(name);
  if (spec == nullptr || spec->type != model::ModuleType::Actuator) return name;
  for (const model::ModuleSpec& m : catalog.modules)
    if (m.type == model::ModuleType::Actuator && sameHousing(m, *spec)) return m.name;
  return name;
}

}  // namespace

std::vector<TwinClass> kinematicClasses(const model::Catalog& catalog, const std::vector<Candidate>& candidates) {
  std::vector<TwinClass> classes;
  std::map<std::vector<std::string>, int> class_of;  // modules by housing, then the placement
  for (int i = 0; i < static_cast<int>(candidates.size()); ++i) {
    std::vector<std::string> key;
    for (const std::string& m : candidates[i].modules) key.push_back(housingName(catalog, m));
    key.push_back(candidates[i].base_label);
    const auto [it, added] = class_of.emplace(std::move(key), static_cast<int>(classes.size()));
    if (added) classes.emplace_back();
    classes[it->second].push_back(i);
  }
  return classes;
}

void dropTorqueAndLoadLimits(model::Chain& chain) {
  for (model::JointInfo& j : chain.joints) j.continuous_torque = j.peak_torque = 0.0;
  chain.carried_limits.clear();
}

std::optional<Design> onOwnChain(const task::TaskSpec& task, const scene::Scene& scene, const Design& found) {
  const Candidate& c = found.candidate;
  const model::Chain chain = model::buildChain(task.catalog, c.modules, c.chain_options);
  const constraints::WaypointModel model(chain, task, scene);
  const DesignProblem problem(model);
  ProblemWorkspace ws(problem);
  Design own = makeDesign(c, chain, problem, problem.point(found.d, found.waypoints), ws);
  own.cost = found.cost;
  if (own.reached.empty()) return std::nullopt;
  return own;
}

}  // namespace modsynth::synth
