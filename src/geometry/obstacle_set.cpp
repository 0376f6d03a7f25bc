#include "modsynth/geometry/obstacle_set.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <fcl/narrowphase/distance.h>

#include "mesh_bvh.hpp"
#include "modsynth/model/chain_builder.hpp"

namespace modsynth::geometry {

struct ObstacleSet::Impl {
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> objects;
  // The ground is not given to FCL: FCL 0.7's GJK crashes on half-spaces (they have no
  // support point), and a capsule's distance to z <= z0 has a closed form.
  std::vector<double> grounds;
};

ObstacleSet::ObstacleSet(const task::TaskSpec& task) : impl_(std::make_unique<Impl>()) {
  for (const auto& o : task.obstacles) {
    std::shared_ptr<fcl::CollisionGeometryd> g;
    fcl::Transform3d T = fcl::Transform3d::Identity();
    switch (o.type) {
      case task::ObstacleType::Sphere:
        g = std::make_shared<fcl::Sphered>(o.radius);
        T.translation() = o.center;
        break;
      case task::ObstacleType::Box:
        g = std::make_shared<fcl::Boxd>(o.size.x(), o.size.y(), o.size.z());
        T.translation() = o.center;
        T.linear() = model::rotationFromRpy(o.rpy_deg * M_PI / 180.0);
        break;
      case task::ObstacleType::Ground:
        impl_->grounds.push_back(o.z);
        continue;
      case task::ObstacleType::Mesh: g = detail::loadMeshBvh(o.file, o.scale); break;
    }
    impl_->objects.push_back(std::make_unique<fcl::CollisionObjectd>(g, T));
  }
}

ObstacleSet::~ObstacleSet() = default;
ObstacleSet::ObstacleSet(ObstacleSet&&) noexcept = default;
ObstacleSet& ObstacleSet::operator=(ObstacleSet&&) noexcept = default;

bool ObstacleSet::empty() const { return impl_->objects.empty() && impl_->grounds.empty(); }

double ObstacleSet::capsuleDistance(const Eigen::Isometry3d& pose, double radius, double length) const {
  double best = std::numeric_limits<double>::infinity();
  const Eigen::Vector3d half_axis = pose.linear().col(2) * (0.5 * length);
  const double lowest = std::min((pose.translation() + half_axis).z(), (pose.translation() - half_axis).z());
  for (double z0 : impl_->grounds) best = std::min(best, lowest - z0 - radius);
  if (impl_->objects.empty()) return best;
  auto capsule = std::make_shared<fcl::Capsuled>(radius, length);
  const fcl::CollisionObjectd link(capsule, fcl::Transform3d(pose.matrix()));
  for (const auto& o : impl_->objects) {
    fcl::DistanceRequestd req;
    req.enable_signed_distance = true;
    fcl::DistanceResultd res;
    fcl::distance(&link, o.get(), req, res);
    best = std::min(best, res.min_distance);
  }
  return best;
}

}  // namespace modsynth::geometry
