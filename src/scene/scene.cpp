#include "modsynth/scene/scene.hpp"

#include <algorithm>
#include <cmath>

#include "modsynth/math/rotation.hpp"
#include "modsynth/task/input_error.hpp"

namespace modsynth::scene {

geometry::SegmentDistance segmentDistance(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const ObstacleShape& o) {
  switch (o.type) {
    case task::ObstacleType::Sphere: {
      auto d = geometry::segmentPoint(a, b, o.center);
      d.distance -= o.radius;
      return d;
    }
    case task::ObstacleType::Ground: return geometry::segmentGround(a, b, o.z);
    case task::ObstacleType::Mesh:
    case task::ObstacleType::Cylinder: return o.sdf->segment(a, b);  // a scene holds a cylinder as a mesh
    case task::ObstacleType::Halfspace: return geometry::segmentPlane(a, b, o.normal, o.offset);
    case task::ObstacleType::Box: break;
  }
  return geometry::segmentBox(a, b, o.center, o.rotation, o.half);
}

int distanceFieldCells(const geometry::TriangleMesh& mesh) {
  const double longest = (mesh.hi - mesh.lo).maxCoeff();
  return static_cast<int>(std::clamp(std::ceil(longest / kFieldVoxel), double(kFieldCellsMin), double(kFieldCellsMax)));
}

Scene::Scene(const task::TaskSpec& task, const std::atomic<bool>* stop) {
  for (const auto& o : task.obstacles) {
    ObstacleShape s;
    s.type = o.type;
    switch (o.type) {
      case task::ObstacleType::Sphere:
        s.center = o.center;
        s.radius = o.radius;
        world_.addSphere(o.center, o.radius);
        break;
      case task::ObstacleType::Box:
        s.center = o.center;
        s.rotation = math::rotationFromRpyDeg(o.rpy_deg);
        s.half = 0.5 * o.size;
        world_.addBox(o.center, s.rotation, o.size);
        break;
      case task::ObstacleType::Ground:
        s.z = o.z;
        world_.addGround(o.z);
        break;
      case task::ObstacleType::Halfspace:
        s.normal = o.normal;
        s.offset = task::planeOffset(o);
        world_.addPlane(s.normal, s.offset);
        break;
      case task::ObstacleType::Cylinder:
      case task::ObstacleType::Mesh: {
        // A cylinder is checked as the prism that holds it (geometry::cylinderPrism), like a mesh.
        s.type = task::ObstacleType::Mesh;
        std::shared_ptr<const geometry::MeshGeometry> mesh;
        const Eigen::Matrix3d rotation = math::rotationFromRpyDeg(o.rpy_deg);
        try {
          geometry::MeshLimits limits;
          limits.stop = stop;
          mesh = std::make_shared<const geometry::MeshGeometry>(
              o.type == task::ObstacleType::Cylinder
                  ? geometry::cylinderPrism(o.radius, o.length, rotation, o.center)
                  : geometry::loadTriangleMesh(o.file, {o.scale, rotation, o.center}, limits));
        } catch (const geometry::MeshError& e) {
          throw task::InputError(o.where + ": " + e.what());
        }
        s.sdf = std::make_shared<const geometry::SignedDistanceField>(*mesh, distanceFieldCells(mesh->mesh()), stop);
        s.mesh = mesh;
        world_.addMesh(mesh);
        break;
      }
    }
    shapes_.push_back(s);
  }
}

}  // namespace modsynth::scene
