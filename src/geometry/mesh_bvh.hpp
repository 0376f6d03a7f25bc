#pragma once
// Internal to the geometry area: a mesh file (any format assimp reads) as an FCL BVH.
#include <memory>
#include <string>

#include <Eigen/Core>
#include <fcl/geometry/bvh/BVH_model.h>

namespace modsynth::geometry::detail {

/// Triangles of every mesh in `file`, vertices scaled by `scale`; `lo`/`hi` (may be
/// null) get the bounding box. Throws std::runtime_error naming the file when it cannot
/// be read or holds no vertex.
std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> loadMeshBvh(const std::string& file, double scale,
                                                         Eigen::Vector3d* lo = nullptr, Eigen::Vector3d* hi = nullptr);

}  // namespace modsynth::geometry::detail
