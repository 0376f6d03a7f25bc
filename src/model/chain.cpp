#include "modsynth/model/chain.hpp"


namespace modsynth::model {

void Chain::index() {
  joint_motions.assign(joints.size(), -1);
  variable_motions.clear();
  variable_bodies.clear();
  for (int k = 0; k < static_cast<int>(motions.size()); ++k) {
    Motion& m = motions[k];
    if (m.type == MotionType::Fixed) {
      m.rotates = !m.rotation.isIdentity(0.0);
      continue;
    }
    variable_motions.push_back(k);
    if (m.type == MotionType::Joint) joint_motions.at(m.variable) = k;
  }
  for (int b = 0; b < static_cast<int>(bodies.size()); ++b)
    if (bodies[b].mass_variable >= 0) variable_bodies.push_back(b);
}

Eigen::VectorXd Chain::designLower() const {
  Eigen::VectorXd v(numDesign());
  for (int i = 0; i < numDesign(); ++i) v[i] = design[i].lower;
  return v;
}

Eigen::VectorXd Chain::designUpper() const {
  Eigen::VectorXd v(numDesign());
  for (int i = 0; i < numDesign(); ++i) v[i] = design[i].upper;
  return v;
}

}  // namespace modsynth::model
