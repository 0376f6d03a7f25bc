#pragma once
// Rotations and angles, shared by every area (Eigen only).
#include <cmath>

#include <Eigen/Core>

namespace modsynth::math {

constexpr double kDegToRad = M_PI / 180.0;

/// R = Rz(yaw) Ry(pitch) Rx(roll) for rpy = (roll, pitch, yaw) in radians: the URDF convention.
Eigen::Matrix3d rotationFromRpy(const Eigen::Vector3d& rpy);

/// The same from degrees (the task file's `rpy_deg`).
inline Eigen::Matrix3d rotationFromRpyDeg(const Eigen::Vector3d& rpy_deg) {
  return rotationFromRpy(rpy_deg * kDegToRad);
}

/// rpy (radians) with rotationFromRpy(rpy) = R for a rotation matrix R; at pitch +-pi/2,
/// where roll and yaw turn about one axis, roll is 0.
Eigen::Vector3d rpyFromRotation(const Eigen::Matrix3d& R);

/// v / |v| without overflow or underflow for any finite non-zero v (scaled by its
/// largest component first); the zero vector for a zero v.
Eigen::Vector3d safeNormalized(const Eigen::Vector3d& v);

}  // namespace modsynth::math
