#include "modsynth/model/carried_mass.hpp"

#include <algorithm>

namespace modsynth::model {

namespace {
bool carries(const Body& b, int module) { return b.is_payload || b.module > module; }
}  // namespace

double maxCarriedMass(const ModuleSpec& module, const std::map<std::string, double>& task_limits) {
  const auto it = task_limits.find(module.name);
  return it == task_limits.end() ? module.max_carried_mass : std::min(module.max_carried_mass, it->second);
}

double carriedMass(const Chain& chain, int module, const Eigen::VectorXd& d) {
  double m = 0.0;
  for (const Body& b : chain.bodies)
    if (carries(b, module)) m += b.mass + (b.mass_variable >= 0 ? b.mass_slope * d[b.mass_variable] : 0.0);
  return m;
}

Eigen::RowVectorXd carriedMassGradient(const Chain& chain, int module) {
  Eigen::RowVectorXd g = Eigen::RowVectorXd::Zero(chain.numDesign());
  for (const Body& b : chain.bodies)
    if (carries(b, module) && b.mass_variable >= 0) g[b.mass_variable] += b.mass_slope;
  return g;
}

double leastCarriedMass(const Chain& chain, int module) {
  const Eigen::RowVectorXd g = carriedMassGradient(chain, module);
  Eigen::VectorXd d = chain.designLower();
  for (int i = 0; i < chain.numDesign(); ++i)
    if (g[i] < 0.0) d[i] = chain.design[i].upper;
  return carriedMass(chain, module, d);
}

const CarriedLimit* unmeetableLoad(const Chain& chain) {
  for (const CarriedLimit& l : chain.carried_limits)
    if (leastCarriedMass(chain, l.module) > l.max_mass) return &l;
  return nullptr;
}

}  // namespace modsynth::model
