#include "modsynth/model/chain.hpp"

#include <stdexcept>

namespace modsynth::model {

double Chain::payloadMass() const {
  double mass = 0.0;
  for (const auto& b : bodies)
    if (b.is_payload) mass += b.mass;
  return mass;
}

bool Chain::fixedToMount(int s) const {
  const int to = segments.at(s).to;
  if (joint_motions.empty() || joint_motions.front() >= to) return true;
  for (int k = joint_motions.front() + 1; k < to; ++k) {
    const Motion& m = motions[k];
    const bool along_z = (m.type == MotionType::Fixed && !m.rotates && m.translation.head<2>().isZero(1e-12)) ||
                         (m.type == MotionType::DesignTranslation && m.axis == 2);
    if (!along_z) return false;
  }
  return true;
}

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
  joints_upstream.clear();
  joint_slot.assign(joints.size(), -1);
  std::vector<int> last_slot(motions.size() + 1, -1);  // per frame f: last slot with motion < f
  std::vector<int> joints_before(motions.size() + 1, 0);
  int joints_seen = 0;
  for (int s = 0; s < static_cast<int>(variable_motions.size()); ++s) {
    const Motion& m = motions[variable_motions[s]];
    joints_upstream.push_back(joints_seen);
    if (m.type == MotionType::Joint) {
      // The statics take the joints upstream of a slot as a prefix 0 .. n-1.
      if (m.variable != joints_seen) throw std::logic_error("Chain::index: joints are not numbered in chain order");
      joint_slot.at(m.variable) = s;
      ++joints_seen;
    }
  }
  for (int f = 1, s = -1; f <= static_cast<int>(motions.size()); ++f) {
    if (motions[f - 1].type != MotionType::Fixed) ++s;
    last_slot[f] = s;
    joints_before[f] = joints_before[f - 1] + (motions[f - 1].type == MotionType::Joint);
  }
  body_slot.clear();
  body_joints.clear();
  for (int b = 0; b < static_cast<int>(bodies.size()); ++b) {
    if (bodies[b].mass_variable >= 0) variable_bodies.push_back(b);
    body_slot.push_back(last_slot.at(bodies[b].frame));
    body_joints.push_back(joints_before.at(bodies[b].frame));
  }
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
