#include "modsynth/synth/candidates.hpp"

#include "modsynth/model/module_interfaces.hpp"

#include <algorithm>
#include <climits>
#include <functional>
#include <cmath>
#include <map>

#include <fmt/format.h>

#include "modsynth/math/rotation.hpp"
#include "modsynth/model/carried_mass.hpp"
#include "modsynth/task/input_error.hpp"

namespace modsynth::synth {

constexpr double kDeg = math::kDegToRad;

model::ChainOptions chainOptions(const task::TaskSpec& task) {
  model::ChainOptions o;
  o.link_length = task.link_length;
  o.payload = task.payload;
  o.joint_limits = task.robot.joint_limits;
  o.max_carried_mass = task.robot.max_carried_mass;
  o.base.position = task.base.position;
  o.base.rpy = task.base.rpy_deg * kDeg;
  if (task.base.region) {
    o.base.free = true;
    o.base.region_min = task.base.region->first;
    o.base.region_max = task.base.region->second;
  }
  return o;
}

namespace {

bool named(const task::TaskSpec& t, const std::string& name) {
  return std::find(t.robot.alphabet.begin(), t.robot.alphabet.end(), name) != t.robot.alphabet.end();
}

bool allowed(const task::TaskSpec& t, const std::string& name) { return t.robot.alphabet.empty() || named(t, name); }

// What joins actuator i to actuator i + 1 in each sequence with `gaps` gaps: the link
// (when there is one), or one of `brackets`, within the stock; the all-link choice
// first, then the others in catalog order, gap by gap from the base; no more than
// `cap` + 1 of them.
void connectorChoices(const model::ModuleSpec* link, const std::vector<const model::ModuleSpec*>& brackets,
                      const task::TaskSpec& t, int gaps, std::size_t cap, std::vector<const model::ModuleSpec*>& prefix,
                      std::vector<std::vector<const model::ModuleSpec*>>& out) {
  if (out.size() > cap) return;
  if (static_cast<int>(prefix.size()) == gaps) {
    out.push_back(prefix);
    return;
  }
  std::vector<const model::ModuleSpec*> options;
  if (link) options.push_back(link);
  options.insert(options.end(), brackets.begin(), brackets.end());
  for (const auto* c : options) {
    // The link's stock also covers the one after the last actuator.
    const int uses = static_cast<int>(std::count(prefix.begin(), prefix.end(), c)) + (c == link ? 1 : 0);
    if (uses >= inStock(t, c->name, gaps + 1)) continue;
    prefix.push_back(c);
    connectorChoices(link, brackets, t, gaps, cap, prefix, out);
    prefix.pop_back();
  }
}

// Sequences of `n` actuators within the stock, with non-increasing continuous torque
// unless `any_order`; no more than `cap` + 1 of them.
void actuatorSequences(const std::vector<const model::ModuleSpec*>& acts, const std::map<std::string, int>& stock,
                       int n, bool any_order, std::size_t cap, std::vector<const model::ModuleSpec*>& prefix,
                       std::vector<std::vector<const model::ModuleSpec*>>& out) {
  if (out.size() > cap) return;
  if (static_cast<int>(prefix.size()) == n) {
    out.push_back(prefix);
    return;
  }
  for (const auto* a : acts) {
    if (!any_order && !prefix.empty() && a->continuous_torque > prefix.back()->continuous_torque) continue;
    const auto it = stock.find(a->name);
    if (it != stock.end() && std::count(prefix.begin(), prefix.end(), a) >= it->second) continue;
    prefix.push_back(a);
    actuatorSequences(acts, stock, n, any_order, cap, prefix, out);
    prefix.pop_back();
  }
}

const model::ModuleSpec* dhModule(const task::TaskSpec& t) {
  for (const auto& m : t.catalog.modules)
    if (allowed(t, m.name) && m.type == model::ModuleType::DhModule) return &m;
  return nullptr;
}

// A module set's sequences with n joints: the base, then actuators (joints adding up
// to n, strongest first, within the stock), each followed by a bracket or none, then a
// tool. Fewer brackets first; nullopt past `limit` (counted before the mounting check).
std::optional<std::vector<std::vector<std::string>>> composedSequences(const task::TaskSpec& t, const ModuleChoices& c,
                                                                       int n, std::size_t limit) {
  std::vector<std::vector<std::string>> out;
  if (!c.base || c.tools.empty()) return out;
  std::vector<std::vector<const model::ModuleSpec*>> seqs;
  std::vector<const model::ModuleSpec*> prefix;
  std::function<void(int)> grow = [&](int joints) {
    if (seqs.size() > limit) return;
    if (joints == n) {
      seqs.push_back(prefix);
      return;
    }
    for (const auto* a : c.actuators) {
      if (joints + a->numJoints() > n) continue;
      if (!t.robot.any_order && !prefix.empty() && a->continuous_torque > prefix.back()->continuous_torque) continue;
      if (std::count(prefix.begin(), prefix.end(), a) >= inStock(t, a->name, n)) continue;
      prefix.push_back(a);
      grow(joints + a->numJoints());
      prefix.pop_back();
    }
  };
  grow(0);
  if (seqs.size() > limit) return std::nullopt;
  std::size_t total = 0;
  for (const auto& s : seqs) {
    double k = std::pow(double(c.brackets.size() + 1), double(s.size())) * double(c.tools.size());
    if (k > double(limit) || (total += std::size_t(k)) > limit) return std::nullopt;
  }
  for (int brackets = 0; brackets <= static_cast<int>(seqs.empty() ? 0 : n); ++brackets)
    for (const auto& s : seqs) {
      if (brackets > static_cast<int>(s.size())) continue;
      const int k = static_cast<int>(s.size());
      std::vector<int> gap(k, 0);  // 0: none, b: brackets[b - 1]
      while (true) {
        if (std::count_if(gap.begin(), gap.end(), [](int g) { return g > 0; }) == brackets)
          for (const auto* tool : c.tools) {
            std::vector<std::string> names{c.base->name};
            for (int i = 0; i < k; ++i) {
              names.push_back(s[i]->name);
              if (gap[i] > 0) names.push_back(c.brackets[gap[i] - 1]->name);
            }
            names.push_back(tool->name);
            bool stocked = true;
            for (const auto& name : names)
              stocked = stocked && std::count(names.begin(), names.end(), name) <= inStock(t, name, n + 2);
            if (stocked && !model::firstMisfit(t.catalog, names)) out.push_back(names);
          }
        int i = 0;
        while (i < k && ++gap[i] > static_cast<int>(c.brackets.size())) gap[i++] = 0;
        if (i == k) break;
      }
    }
  return out;
}

// The module sequences with n joints, or nullopt when there are more than `limit`
// (counted as actuator sequences times connector choices, before the mounting check).
std::optional<std::vector<std::vector<std::string>>> sequencesWithDof(const task::TaskSpec& t, int n,
                                                                      std::size_t limit) {
  std::vector<std::vector<std::string>> out;
  const auto& cat = t.catalog;
  if (const ModuleChoices c = moduleChoices(t); c.composed) return composedSequences(t, c, n, limit);
  if (const model::ModuleSpec* dh = dhModule(t)) {
    const auto it = t.robot.stock.find(dh->name);
    if (it == t.robot.stock.end() || it->second >= n) out.emplace_back(n, dh->name);
    return out;
  }
  const ModuleChoices choices = moduleChoices(t);
  const auto& link = choices.link;
  const auto& tool = choices.tool;
  const auto& brackets = choices.brackets;
  std::vector<std::vector<const model::ModuleSpec*>> seqs;
  std::vector<const model::ModuleSpec*> prefix;
  actuatorSequences(choices.actuators, t.robot.stock, n, t.robot.any_order, limit, prefix, seqs);
  if (seqs.size() > limit) return std::nullopt;
  std::vector<std::vector<const model::ModuleSpec*>> joins;
  if (!brackets.empty()) {
    std::vector<const model::ModuleSpec*> chosen;
    connectorChoices(link, brackets, t, n - 1, limit / std::max<std::size_t>(1, seqs.size()), chosen, joins);
    if (!joins.empty() && seqs.size() * joins.size() > limit) return std::nullopt;
  }
  // Lighter sequences first; among equals, the strongest-first order of the actuators.
  auto mass = [](const std::vector<const model::ModuleSpec*>& s) {
    double m = 0.0;
    for (const auto* a : s) m += a->mass;
    return m;
  };
  std::stable_sort(seqs.begin(), seqs.end(), [&](const auto& a, const auto& b) { return mass(a) < mass(b); });
  const int links_in_stock = link && t.robot.stock.count(link->name) ? t.robot.stock.at(link->name) : n;
  for (const auto& s : seqs) {
    if (brackets.empty()) {  // the link after every actuator while the stock lasts
      std::vector<std::string> names;
      int links = 0;
      for (const auto* a : s) {
        names.push_back(a->name);
        if (link && links < links_in_stock) names.push_back(link->name), ++links;
      }
      if (tool) names.push_back(tool->name);
      if (!model::firstMisfit(cat, names)) out.push_back(names);  // e.g. two actuators without a link between
      continue;
    }
    for (const auto& join : joins) {
      std::vector<std::string> names;
      for (int i = 0; i < n; ++i) {
        names.push_back(s[i]->name);
        if (i + 1 < n) names.push_back(join[i]->name);
      }
      if (link && inStock(t, link->name, n) > 0) names.push_back(link->name);
      if (tool) names.push_back(tool->name);
      if (!model::firstMisfit(cat, names)) out.push_back(names);  // a bracket that does not mount there
    }
  }
  return out;
}

bool hasLoadLimits(const task::TaskSpec& task) {
  return std::any_of(task.catalog.modules.begin(), task.catalog.modules.end(), [&](const auto& m) {
    return std::isfinite(model::maxCarriedMass(m, task.robot.max_carried_mass));
  });
}

}  // namespace

int inStock(const task::TaskSpec& t, const std::string& name, int otherwise) {
  const auto it = t.robot.stock.find(name);
  return it == t.robot.stock.end() ? otherwise : it->second;
}

ModuleChoices moduleChoices(const task::TaskSpec& t) {
  ModuleChoices out;
  if (!t.catalog.modules.empty() && t.catalog.modules.front().type == model::ModuleType::Composed) {
    out.composed = true;
    for (const auto& m : t.catalog.modules) {
      const bool is_base = m.connector_in.type == "base", is_tool = m.connector_out.type == "eef";
      if (is_base && !out.base) out.base = &m;  // the base need not be listed in the alphabet
      if (is_base || !allowed(t, m.name)) continue;
      if (is_tool) out.tools.push_back(&m);
      else if (m.numJoints() > 0) out.actuators.push_back(&m);
      else out.brackets.push_back(&m);
    }
    if (!out.tools.empty()) out.tool = out.tools.front();
    std::stable_sort(out.actuators.begin(), out.actuators.end(),
                     [](auto* a, auto* b) { return a->continuous_torque > b->continuous_torque; });
    out.joints_per_actuator = out.actuators.empty() ? 0 : out.actuators.front()->numJoints();
    for (const auto* a : out.actuators)
      if (a->numJoints() != out.joints_per_actuator) out.joints_per_actuator = 0;
    return out;
  }
  for (const auto& m : t.catalog.modules) {
    if (!allowed(t, m.name)) continue;
    if (m.type == model::ModuleType::Actuator) out.actuators.push_back(&m);
    if (m.type == model::ModuleType::Link && !out.link) out.link = &m;
    // A bracket only when the alphabet names it: the default alphabet would multiply
    // every sequence by (1 + brackets)^(joints - 1).
    if (m.type == model::ModuleType::Bracket && named(t, m.name)) out.brackets.push_back(&m);
  }
  for (const auto& m : t.catalog.modules)  // the tool need not be listed in the alphabet
    if (m.type == model::ModuleType::EndEffector && !out.tool) out.tool = &m;
  std::stable_sort(out.actuators.begin(), out.actuators.end(),
                   [](auto* a, auto* b) { return a->continuous_torque > b->continuous_torque; });
  return out;
}

int placementCount(const task::TaskSpec& task) {
  if (!task.base.grid) return 1;
  const auto& g = *task.base.grid;
  return static_cast<int>(g.yaw_deg.size() * g.x.size() * g.y.size());
}

Candidate placedCandidate(const task::TaskSpec& task, int dof, const std::vector<std::string>& modules, int placement) {
  if (!task.base.grid) return {dof, modules, chainOptions(task), task.base.label};
  const auto& g = *task.base.grid;
  const int per_yaw = static_cast<int>(g.x.size() * g.y.size());
  const double yaw = g.yaw_deg.at(placement / per_yaw);
  const double x = g.x.at(placement % per_yaw / g.y.size());
  const double y = g.y.at(placement % g.y.size());
  Candidate c{dof, modules, chainOptions(task), fmt::format("grid x={:g} y={:g} yaw={:g}", x, y, yaw)};
  c.chain_options.base.position = Eigen::Vector3d(x, y, task.base.position.z());
  c.chain_options.base.rpy.z() += yaw * kDeg;
  return c;
}

bool overloaded(const task::TaskSpec& task, const std::vector<std::string>& modules) {
  return hasLoadLimits(task) && model::unmeetableLoad(model::buildChain(task.catalog, modules, chainOptions(task)));
}

std::vector<int> candidateLevels(const task::TaskSpec& task) {
  if (!task.robot.modules.empty())
    return {model::buildChain(task.catalog, task.robot.modules, chainOptions(task)).numJoints()};
  std::vector<int> out;
  for (int n = task.robot.dof->min; n <= task.robot.dof->max; ++n) out.push_back(n);
  return out;
}

std::optional<std::vector<Candidate>> levelCandidates(const task::TaskSpec& task, int dof, int limit) {
  std::vector<std::vector<std::string>> sequences;
  if (!task.robot.modules.empty()) {
    sequences.push_back(task.robot.modules);
  } else {
    const int placements = placementCount(task);
    auto level = sequencesWithDof(task, dof, static_cast<std::size_t>(std::max(0, limit / placements)));
    if (!level) return std::nullopt;
    for (auto& s : *level)
      // A load limit no link length meets: no design of the sequence is feasible.
      if (!overloaded(task, s)) sequences.push_back(std::move(s));
  }
  std::vector<Candidate> out;
  for (const auto& modules : sequences)
    for (int p = 0; p < placementCount(task); ++p) out.push_back(placedCandidate(task, dof, modules, p));
  return out;
}

std::optional<std::vector<Candidate>> racedCandidates(const task::TaskSpec& task, int dof) {
  using Search = task::SolverSettings::Search;
  const bool composable = task.robot.modules.empty() && !moduleChoices(task).actuators.empty();
  if (!composable || task.solver.search == Search::Race) return levelCandidates(task, dof, INT_MAX);
  if (task.solver.search == Search::Auto) return levelCandidates(task, dof, task::SolverSettings::kRaceLimit);
  return std::nullopt;
}

void checkRaceFits(const task::TaskSpec& task) {
  if (task.solver.search != task::SolverSettings::Search::Race || !task.robot.modules.empty()) return;
  for (const int dof : candidateLevels(task))
    if (!levelCandidates(task, dof, task::SolverSettings::kRaceMaximum))
      throw task::InputError(fmt::format(
          "{}: race: more than {} candidates with {} joints, too many to race (each is built at once); use auto or "
          "genetic",
          task.solver.search_where.empty() ? task.file + ": solver.search" : task.solver.search_where,
          task::SolverSettings::kRaceMaximum, dof));
}

std::vector<Candidate> enumerateCandidates(const task::TaskSpec& task, int limit) {
  std::vector<Candidate> out;
  for (const int dof : candidateLevels(task)) {
    auto level = levelCandidates(task, dof, limit);
    if (!level)
      throw std::length_error(fmt::format("the search has more than {} candidates with {} joints", limit, dof));
    out.insert(out.end(), level->begin(), level->end());
  }
  return out;
}

}  // namespace modsynth::synth
