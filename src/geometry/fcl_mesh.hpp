#pragma once
// Internal to the geometry area: the FCL side of MeshGeometry.
#include <memory>

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/narrowphase/collision_object.h>

#include "modsynth/geometry/triangle_mesh.hpp"

namespace modsynth::geometry {

struct MeshGeometry::Impl {
  TriangleMesh mesh;
  std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> bvh;
  /// Built once: making a CollisionObject recomputes the whole BVH's bounding box.
  std::unique_ptr<fcl::CollisionObjectd> object;
};

}  // namespace modsynth::geometry
