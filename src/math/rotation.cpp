#include "modsynth/math/rotation.hpp"

#include <Eigen/Geometry>

namespace modsynth::math {

Eigen::Matrix3d rotationFromRpy(const Eigen::Vector3d& rpy) {
  return (Eigen::AngleAxisd(rpy[2], Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy[1], Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy[0], Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Eigen::Vector3d safeNormalized(const Eigen::Vector3d& v) {
  const double scale = v.cwiseAbs().maxCoeff();
  if (!(scale > 0.0)) return Eigen::Vector3d::Zero();
  const Eigen::Vector3d u = v / scale;  // largest component now +-1: the norm cannot overflow
  return u / u.norm();
}

}  // namespace modsynth::math
