#pragma once
// An obstacle as the constraint rows see it: an analytic primitive, or a mesh through
// its signed distance field.
#include <memory>

#include <Eigen/Core>

#include "modsynth/geometry/distance.hpp"
#include "modsynth/geometry/signed_distance_field.hpp"
#include "modsynth/geometry/triangle_mesh.hpp"
#include "modsynth/task/task_spec.hpp"

namespace modsynth::scene {

struct ObstacleShape {
  task::ObstacleType type = task::ObstacleType::Sphere;
  Eigen::Vector3d center = Eigen::Vector3d::Zero();        ///< sphere, box
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  ///< box
  Eigen::Vector3d half = Eigen::Vector3d::Zero();          ///< box half extents
  double radius = 0.0;                                     ///< sphere
  double z = 0.0;                                          ///< ground: solid below z
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();       ///< halfspace: solid where normal . x < offset
  double offset = 0.0;
  std::shared_ptr<const geometry::SignedDistanceField> sdf;  ///< mesh
  std::shared_ptr<const geometry::MeshGeometry> mesh;        ///< mesh: its triangles, for pictures
};

/// Signed distance from segment [a, b] (a link's centre line) to the obstacle's surface,
/// with its gradient with respect to a and b; conservative for meshes.
geometry::SegmentDistance segmentDistance(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const ObstacleShape& o);

}  // namespace modsynth::scene
