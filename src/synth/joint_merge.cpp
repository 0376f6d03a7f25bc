#include "modsynth/synth/joint_merge.hpp"

#include <algorithm>

#include "modsynth/model/module_interfaces.hpp"

namespace modsynth::synth {
namespace {

// The module of each design variable and its kind (the name after the module's prefix).
struct VariableKey {
  int module = -1;
  std::string kind;
};

std::vector<VariableKey> variableKeys(const model::Chain& chain) {
  std::vector<VariableKey> keys(chain.design.size());
  for (const auto& m : chain.motions)
    if ((m.type == model::MotionType::DesignRotation || m.type == model::MotionType::DesignTranslation) && m.variable >= 0)
      keys[m.variable].module = m.module;
  for (std::size_t v = 0; v < keys.size(); ++v) {
    const std::string& name = chain.design[v].name;
    keys[v].kind = name.rfind("base.", 0) == 0 ? name : name.substr(name.find('.'));
    if (name.rfind("base.", 0) == 0) keys[v].module = -1;
  }
  return keys;
}

}  // namespace

std::optional<MergedModules> mergeJoints(const model::Catalog& catalog, const model::Chain& chain, int j) {
  if (j < 0 || j + 1 >= chain.numJoints()) return std::nullopt;
  const int a = chain.joints[j].module, b = chain.joints[j + 1].module;
  const model::ModuleSpec* sa = catalog.find(chain.modules[a]);
  const model::ModuleSpec* sb = catalog.find(chain.modules[b]);
  if (!sa || !sb) return std::nullopt;
  MergedModules out;
  for (int i = 0; i < static_cast<int>(chain.modules.size()); ++i) {
    if (sa->type == model::ModuleType::DhModule) {
      if (i == a) continue;  // its offset, link and twist are the segment between the joints
    } else if (i == a) {
      // One actuator for both: the stronger one, where the first stood.
      const bool keep_b = sb->continuous_torque > sa->continuous_torque;
      out.modules.push_back(keep_b ? chain.modules[b] : chain.modules[a]);
      out.origin.push_back(keep_b ? b : a);
      continue;
    } else if (i > a && i <= b) {
      continue;  // the links and brackets between the two, and the second actuator
    }
    out.modules.push_back(chain.modules[i]);
    out.origin.push_back(i);
  }
  if (model::firstMisfit(catalog, out.modules)) return std::nullopt;
  return out;
}

Eigen::VectorXd carryDesign(const model::Chain& from, const Eigen::VectorXd& d, const model::Chain& to,
                            const std::vector<int>& origin) {
  const std::vector<VariableKey> from_keys = variableKeys(from), to_keys = variableKeys(to);
  const Eigen::VectorXd lo = to.designLower(), hi = to.designUpper();
  Eigen::VectorXd out = 0.5 * (lo + hi);
  for (std::size_t v = 0; v < to_keys.size(); ++v) {
    const int module = to_keys[v].module < 0 ? -1 : origin.at(to_keys[v].module);
    for (std::size_t w = 0; w < from_keys.size(); ++w)
      if (from_keys[w].module == module && from_keys[w].kind == to_keys[v].kind)
        out[v] = std::clamp(d[w], lo[v], hi[v]);
  }
  return out;
}

Eigen::VectorXd mergeAngles(const Eigen::VectorXd& q, int j) {
  Eigen::VectorXd out(q.size() - 1);
  for (int i = 0, k = 0; i < q.size(); ++i) {
    if (i == j + 1) continue;
    out[k++] = i == j ? q[j] + q[j + 1] : q[i];
  }
  return out;
}

}  // namespace modsynth::synth
