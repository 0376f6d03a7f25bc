#pragma once
// A task's obstacles, converted once (DESIGN.md, "Scene"): the shapes of the constraint
// rows (primitives and mesh distance fields) and the FCL world of the independent
// checks (meshes as BVHs). Built once per task and passed by reference; nothing here is
// cached between tasks.
#include <atomic>
#include <memory>
#include <vector>

#include "modsynth/geometry/collision_world.hpp"
#include "modsynth/scene/obstacle_shape.hpp"
#include "modsynth/task/task_spec.hpp"

namespace modsynth::scene {

/// A mesh's distance field has voxels of about kFieldVoxel metres, and from
/// kFieldCellsMin to kFieldCellsMax of them along the mesh's longest side: a query keeps
/// about a voxel from the mesh, so a coarse field of a machine-sized mesh would shut
/// the arm out of its openings.
constexpr double kFieldVoxel = 0.025;
constexpr int kFieldCellsMin = 40, kFieldCellsMax = 160;
int distanceFieldCells(const geometry::TriangleMesh& mesh);

class Scene {
 public:
  /// Reads every mesh of `task` once (one file read, one BVH and one distance field per
  /// obstacle). Throws task::InputError at the obstacle's line when a mesh is not valid,
  /// geometry::MeshReadStopped when `stop` is set while a mesh is read.
  explicit Scene(const task::TaskSpec& task, const std::atomic<bool>* stop = nullptr);
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;

  const std::vector<ObstacleShape>& shapes() const { return shapes_; }
  const geometry::CollisionWorld& world() const { return world_; }
  bool empty() const { return shapes_.empty(); }

 private:
  std::vector<ObstacleShape> shapes_;
  geometry::CollisionWorld world_;
};

}  // namespace modsynth::scene
