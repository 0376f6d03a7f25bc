#include "modsynth/math/rotation.hpp"

#include <Eigen/Geometry>

namespace modsynth::math {

Eigen::Matrix3d rotationFromRpy(const Eigen::Vector3d& rpy) {
  return (Eigen::AngleAxisd(rpy[2], Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy[1], Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy[0], Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Eigen::Vector3d rpyFromRotation(const Eigen::Matrix3d& R) {
  const double s = -R(2, 0);
  if (std::abs(s) >= 1.0 - 1e-12) {
    const double pitch = std::copysign(M_PI / 2.0, s);
    return {0.0, pitch, std::atan2(-R(0, 1), R(1, 1)) + 0.0};
  }
  // + 0.0: a zero angle is +0, never -0 (as a file or message prints it).
  return {std::atan2(R(2, 1), R(2, 2)) + 0.0, std::asin(s) + 0.0, std::atan2(R(1, 0), R(0, 0)) + 0.0};
}

Eigen::Vector3d safeNormalized(const Eigen::Vector3d& v) {
  const double scale = v.cwiseAbs().maxCoeff();
  if (!(scale > 0.0)) return Eigen::Vector3d::Zero();
  const Eigen::Vector3d u = v / scale;  // largest component now +-1: the norm cannot overflow
  return u / u.norm();
}

}  // namespace modsynth::math
