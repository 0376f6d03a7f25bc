#include "modsynth/synth/assembly_space.hpp"

#include <algorithm>
#include <stdexcept>

#include "modsynth/model/module_interfaces.hpp"

namespace modsynth::synth {

AssemblySpace::AssemblySpace(const task::TaskSpec& task, int dof)
    : task_(task), dof_(dof), choices_(moduleChoices(task)), placements_(placementCount(task)) {
  if (dof < 1 || choices_.actuators.empty()) throw std::invalid_argument("AssemblySpace: no actuators to compose");
  if (choices_.link) joiners_.push_back(choices_.link);
  joiners_.insert(joiners_.end(), choices_.brackets.begin(), choices_.brackets.end());
}

int AssemblySpace::draw(std::mt19937_64& rng, int n) const {
  return static_cast<int>(std::uniform_int_distribution<int>(0, n - 1)(rng));
}

std::optional<Candidate> AssemblySpace::candidate(const AssemblyGenome& g) const {
  const auto& acts = choices_.actuators;
  std::vector<std::string> names;
  for (int i = 0; i < dof_; ++i) {
    const model::ModuleSpec* a = acts.at(g.actuators.at(i));
    // Strongest first from the base unless the task lifts the order (as enumerated).
    if (!task_.robot.any_order && i > 0 && a->continuous_torque > acts.at(g.actuators[i - 1])->continuous_torque)
      return std::nullopt;
    names.push_back(a->name);
    if (i + 1 < dof_ && !joiners_.empty()) names.push_back(joiners_.at(g.joins.at(i))->name);
  }
  const auto* link = choices_.link;
  // The link's stock also covers the one after the last actuator.
  if (link && inStock(task_, link->name, dof_) > 0) names.push_back(link->name);
  if (choices_.tool) names.push_back(choices_.tool->name);
  for (const std::string& name : names) {
    const int used = static_cast<int>(std::count(names.begin(), names.end(), name));
    if (used > inStock(task_, name, used)) return std::nullopt;
  }
  if (model::firstMisfit(task_.catalog, names) || overloaded(task_, names)) return std::nullopt;
  return placedCandidate(task_, dof_, names, g.placement);
}

AssemblyGenome AssemblySpace::random(std::mt19937_64& rng) const {
  AssemblyGenome g;
  for (int i = 0; i < dof_; ++i) g.actuators.push_back(draw(rng, static_cast<int>(choices_.actuators.size())));
  if (!joiners_.empty())
    for (int i = 0; i + 1 < dof_; ++i) g.joins.push_back(draw(rng, static_cast<int>(joiners_.size())));
  g.placement = draw(rng, placements_);
  return g;
}

AssemblyGenome AssemblySpace::crossover(const AssemblyGenome& a, const AssemblyGenome& b,
                                        std::mt19937_64& rng) const {
  AssemblyGenome child = a;
  const int cut = dof_ > 1 ? 1 + draw(rng, dof_ - 1) : dof_;
  for (int i = cut; i < dof_; ++i) child.actuators[i] = b.actuators[i];
  for (int i = cut; i < static_cast<int>(child.joins.size()); ++i) child.joins[i] = b.joins[i];
  if (draw(rng, 2)) child.placement = b.placement;
  return child;
}

void AssemblySpace::mutate(AssemblyGenome& g, std::mt19937_64& rng) const {
  const int genes = static_cast<int>(g.actuators.size() + g.joins.size()) + 1;
  for (int& a : g.actuators)
    if (draw(rng, genes) == 0) a = draw(rng, static_cast<int>(choices_.actuators.size()));
  for (int& j : g.joins)
    if (draw(rng, genes) == 0) j = draw(rng, static_cast<int>(joiners_.size()));
  if (draw(rng, genes) == 0) g.placement = draw(rng, placements_);
}

}  // namespace modsynth::synth
