#include "modsynth/model/chain.hpp"

#include <stdexcept>
#include <string>

namespace modsynth::model {

int Chain::jointMotion(int j) const {
  for (int k = 0; k < static_cast<int>(motions.size()); ++k)
    if (motions[k].type == MotionType::Joint && motions[k].variable == j) return k;
  throw std::invalid_argument("Chain::jointMotion: no joint " + std::to_string(j));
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
