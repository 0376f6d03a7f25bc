#pragma once
// The task's obstacles as FCL collision objects (meshes loaded with assimp as BVH
// models), for distance queries that are independent of the solver's own geometry.
#include <memory>
#include <vector>

#include <Eigen/Geometry>

#include "modsynth/task/task_spec.hpp"

namespace modsynth::geometry {

class ObstacleSet {
 public:
  /// Throws std::runtime_error when a mesh cannot be read.
  explicit ObstacleSet(const task::TaskSpec& task);
  ~ObstacleSet();
  ObstacleSet(ObstacleSet&&) noexcept;
  ObstacleSet& operator=(ObstacleSet&&) noexcept;

  bool empty() const;
  /// Smallest FCL distance from a capsule (axis z of `pose`, centred on it) to any
  /// obstacle; +inf without obstacles. A capsule of radius r is the set of points
  /// within r of its centre line, so this is the centre line's distance less r.
  double capsuleDistance(const Eigen::Isometry3d& pose, double radius, double length) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace modsynth::geometry
