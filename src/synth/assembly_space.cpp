#include "modsynth/synth/assembly_space.hpp"

#include <algorithm>
#include <stdexcept>

#include "modsynth/model/chain_builder.hpp"
#include "modsynth/model/module_interfaces.hpp"

namespace modsynth::synth {

AssemblySpace::AssemblySpace(const task::TaskSpec& task, int dof)
    : task_(task), dof_(dof), choices_(moduleChoices(task)), placements_(placementCount(task)) {
  if (dof < 1 || choices_.actuators.empty()) throw std::invalid_argument("AssemblySpace: no actuators to compose");
  if (choices_.link) joiners_.push_back(choices_.link);
  if (choices_.composed) joiners_.push_back(nullptr);
  joiners_.insert(joiners_.end(), choices_.brackets.begin(), choices_.brackets.end());
  const int per = choices_.joints_per_actuator;
  // Actuators of different joint counts, or a level they cannot add up to: no genome
  // stands for a candidate (the level has none the genes can name).
  slots_ = !choices_.composed ? dof : per > 0 && dof % per == 0 ? dof / per : 0;
}

int AssemblySpace::draw(std::mt19937_64& rng, int n) const {
  return static_cast<int>(std::uniform_int_distribution<int>(0, n - 1)(rng));
}

std::optional<Candidate> AssemblySpace::candidate(const AssemblyGenome& g) const {
  const auto& acts = choices_.actuators;
  std::vector<std::string> names;
  if (choices_.composed) {
    if (slots_ == 0 || !choices_.base || choices_.tools.empty()) return std::nullopt;
    names.push_back(choices_.base->name);
    for (int i = 0; i < slots_; ++i) {
      const model::ModuleSpec* a = acts.at(g.actuators.at(i));
      if (!task_.robot.any_order && i > 0 && a->continuous_torque > acts.at(g.actuators[i - 1])->continuous_torque)
        return std::nullopt;
      names.push_back(a->name);
      if (const auto* j = joiners_.at(g.joins.at(i))) names.push_back(j->name);
    }
    names.push_back(choices_.tools.at(g.tool)->name);
  }
  for (int i = 0; i < dof_ && !choices_.composed; ++i) {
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
  if (choices_.tool && !choices_.composed) names.push_back(choices_.tool->name);
  for (const std::string& name : names) {
    const int used = static_cast<int>(std::count(names.begin(), names.end(), name));
    if (used > inStock(task_, name, used)) return std::nullopt;
  }
  if (model::firstMisfit(task_.catalog, names) || overloaded(task_, names)) return std::nullopt;
  return placedCandidate(task_, dof_, names, g.placement);
}

AssemblyGenome AssemblySpace::random(std::mt19937_64& rng) const {
  AssemblyGenome g;
  for (int i = 0; i < slots_; ++i) g.actuators.push_back(draw(rng, static_cast<int>(choices_.actuators.size())));
  if (!joiners_.empty())
    for (int i = 0; i + (choices_.composed ? 0 : 1) < slots_; ++i)
      g.joins.push_back(draw(rng, static_cast<int>(joiners_.size())));
  g.placement = draw(rng, placements_);
  if (choices_.tools.size() > 1) g.tool = draw(rng, static_cast<int>(choices_.tools.size()));
  return g;
}

AssemblyGenome AssemblySpace::crossover(const AssemblyGenome& a, const AssemblyGenome& b,
                                        std::mt19937_64& rng) const {
  AssemblyGenome child = a;
  const int cut = slots_ > 1 ? 1 + draw(rng, slots_ - 1) : slots_;
  for (int i = cut; i < slots_; ++i) child.actuators[i] = b.actuators[i];
  for (int i = cut; i < static_cast<int>(child.joins.size()); ++i) child.joins[i] = b.joins[i];
  if (draw(rng, 2)) child.placement = b.placement;
  if (choices_.tools.size() > 1 && draw(rng, 2)) child.tool = b.tool;
  return child;
}

void AssemblySpace::mutate(AssemblyGenome& g, std::mt19937_64& rng) const {
  const int genes = static_cast<int>(g.actuators.size() + g.joins.size()) + 1;
  for (int& a : g.actuators)
    if (draw(rng, genes) == 0) a = draw(rng, static_cast<int>(choices_.actuators.size()));
  for (int& j : g.joins)
    if (draw(rng, genes) == 0) j = draw(rng, static_cast<int>(joiners_.size()));
  if (draw(rng, genes) == 0) g.placement = draw(rng, placements_);
  if (choices_.tools.size() > 1 && draw(rng, genes) == 0) g.tool = draw(rng, static_cast<int>(choices_.tools.size()));
}

model::ReachBound AssemblySpace::reachBound() const {
  // Every module once in one chain (the builder checks no mounting), to read what each
  // adds; a module's motions depend on it alone.
  std::vector<std::string> all;
  if (choices_.composed && choices_.base) all.push_back(choices_.base->name);
  const int first = static_cast<int>(all.size());
  for (const auto* a : choices_.actuators) all.push_back(a->name);
  for (const auto* j : joiners_)
    if (j) all.push_back(j->name);
  const int tools_at = static_cast<int>(all.size());
  for (const auto* t : choices_.composed ? choices_.tools : std::vector<const model::ModuleSpec*>{choices_.tool})
    if (t) all.push_back(t->name);
  const model::Chain chain = model::buildChain(task_.catalog, all, chainOptions(task_));
  double actuator = 0.0, joiner = 0.0, tool = 0.0;
  const int acts = static_cast<int>(choices_.actuators.size());
  for (int i = first; i < first + acts; ++i) actuator = std::max(actuator, model::moduleReach(chain, i));
  for (int i = first + acts; i < tools_at; ++i) joiner = std::max(joiner, model::moduleReach(chain, i));
  for (int i = tools_at; i < static_cast<int>(all.size()); ++i) tool = std::max(tool, model::moduleReach(chain, i));
  model::ReachBound out;
  out.radius = std::max(slots_, 1) * (actuator + joiner) + tool + (first > 0 ? model::moduleReach(chain, 0) : 0.0);
  for (int p = 0; p < placements_; ++p) {
    std::vector<std::string> one{choices_.actuators.front()->name};
    if (first > 0) one.insert(one.begin(), choices_.base->name);
    const Candidate placed = placedCandidate(task_, dof_, one, p);
    const model::ReachBound b = model::reachBound(model::buildChain(task_.catalog, placed.modules, placed.chain_options));
    out.lo = p == 0 ? b.lo : Eigen::Vector3d(out.lo.cwiseMin(b.lo));
    out.hi = p == 0 ? b.hi : Eigen::Vector3d(out.hi.cwiseMax(b.hi));
  }
  return out;
}

}  // namespace modsynth::synth
