#pragma once
// A signed distance field of a closed triangle mesh on a voxel grid, for the NLP's
// clearance rows (DESIGN.md: "a signed distance field for meshes"). Grid values are
// FCL distances to the mesh; signs come from a flood fill from the grid's border
// through voxels that do not touch the surface, so any closed mesh works, concave
// ones included. Between grid points the field is trilinear. Queries subtract a safety
// margin of about one voxel, so a row that holds here also holds against the real
// mesh (which FCL checks exactly afterwards).
#include <string>
#include <atomic>
#include <vector>

#include <Eigen/Core>

#include "modsynth/geometry/distance.hpp"
#include "modsynth/geometry/triangle_mesh.hpp"

namespace modsynth::geometry {

class SignedDistanceField {
 public:
  /// The field of `mesh`, `cells` voxels along the longest side of the padded box.
  /// `stop` set (a signal) gives up at once: MeshReadStopped.
  explicit SignedDistanceField(const MeshGeometry& mesh, int cells = 40, const std::atomic<bool>* stop = nullptr);

  /// What a query at a non-finite point returns: deep inside, with a zero gradient.
  static constexpr double kUnknown = -1e9;

  double voxel() const { return voxel_; }
  double safety() const { return safety_; }
  /// The interpolated field at p (m) and its gradient; beyond the grid (at least 0.1 m
  /// from the mesh), the distance to the mesh's bounding box, a lower bound.
  double value(const Eigen::Vector3d& p, Eigen::Vector3d* gradient = nullptr) const;
  /// Conservative signed distance from segment [a, b] to the mesh (sampled at half a
  /// voxel inside the grid, the bounding box's distance in closed form outside it, less
  /// the safety margin), with its gradient at the closest point. Its cost is bounded by
  /// the grid's size, whatever the segment's length.
  SegmentDistance segment(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const;

 private:
  double at(int i, int j, int k) const { return grid_[(static_cast<std::size_t>(k) * ny_ + j) * nx_ + i]; }
  Eigen::Vector3d origin_, box_center_, box_half_;
  double voxel_ = 0.0, safety_ = 0.0;
  int nx_ = 0, ny_ = 0, nz_ = 0;
  std::vector<double> grid_;
};

}  // namespace modsynth::geometry
