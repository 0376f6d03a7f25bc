#pragma once
// Obstacles as FCL collision objects, for distance queries that are independent of the
// solver's own geometry: spheres, boxes, meshes (their BVH) and ground half-spaces.
#include <memory>
#include <vector>

#include <Eigen/Geometry>

#include "modsynth/geometry/triangle_mesh.hpp"

namespace modsynth::geometry {

class CollisionWorld {
 public:
  CollisionWorld();
  ~CollisionWorld();
  CollisionWorld(CollisionWorld&&) noexcept;
  CollisionWorld& operator=(CollisionWorld&&) noexcept;

  void addSphere(const Eigen::Vector3d& center, double radius);
  /// A box with full edge lengths `size`, rotated by R about its centre.
  void addBox(const Eigen::Vector3d& center, const Eigen::Matrix3d& R, const Eigen::Vector3d& size);
  /// Everything below z is solid.
  void addGround(double z);
  /// Everything on the side n . x < offset is solid (n a unit vector).
  void addPlane(const Eigen::Vector3d& n, double offset);
  void addMesh(std::shared_ptr<const MeshGeometry> mesh);

  bool empty() const;
  /// Smallest distance from a capsule (axis z of `pose`, centred on it) to any obstacle;
  /// +inf without obstacles. A capsule of radius r is the set of points within r of its
  /// centre line, so this is the centre line's distance less r. Where they overlap,
  /// minus the depth (FCL's collision query; 0 for a graze it finds no contact in).
  double capsuleDistance(const Eigen::Isometry3d& pose, double radius, double length) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace modsynth::geometry
