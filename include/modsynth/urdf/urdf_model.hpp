#pragma once
// A serial URDF read with urdfdom into plain data, for checks that must not trust the
// solver: joint origins and axes, link inertials, collision cylinders and visual geometry,
// all in the frames the file gives them.
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace modsynth::urdf {

struct UrdfCylinder {
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  ///< in its link frame; axis z
  double radius = 0.0;
  double length = 0.0;
};

/// A visual element: a box (size), cylinder (radius, length along z) or sphere (radius).
struct UrdfVisual {
  enum class Kind { Box, Cylinder, Sphere, Other };
  std::string name;
  Kind kind = Kind::Other;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  ///< in its link frame
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  double radius = 0.0, length = 0.0;
  Eigen::Vector4d rgba = Eigen::Vector4d(0.6, 0.6, 0.6, 1.0);  ///< its material's colour
};

struct UrdfLink {
  std::string name;
  double mass = 0.0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();  ///< in the link frame
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  ///< about the COM, in the link frame's axes
  std::vector<UrdfCylinder> cylinders;  ///< collision cylinders
  std::vector<UrdfVisual> visuals;      ///< in file order
};

/// links[0] is the root; joints[i] connects links[i] (parent) to links[i + 1] (child).
struct UrdfJoint {
  std::string name;
  bool revolute = false;  ///< else fixed
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  double lower = 0.0, upper = 0.0, effort = 0.0, velocity = 0.0;
};

struct UrdfModel {
  std::vector<UrdfLink> links;
  std::vector<UrdfJoint> joints;
  int numRevolute() const;
  int linkIndex(const std::string& name) const;  ///< -1 if absent
  /// World poses of every link for revolute angles q (in joint order).
  std::vector<Eigen::Isometry3d> linkPoses(const Eigen::VectorXd& q) const;
};

/// Parses a serial-chain URDF (a path of links from the root). Throws std::runtime_error.
UrdfModel readUrdf(const std::string& xml);
UrdfModel readUrdfFile(const std::string& path);

}  // namespace modsynth::urdf
