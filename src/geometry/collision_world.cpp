#include "modsynth/geometry/collision_world.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include "fcl_mesh.hpp"

namespace modsynth::geometry {
namespace {

// How deep two touching objects overlap, from FCL's collision query with contacts (what
// FCL itself does for meshes). Not its signed distance: libccd's EPA there throws on
// some touching capsule-sphere pairs ("the origin is outside of the polytope") and
// leaks what it allocated. 0 when the collision query finds no overlap (a graze).
double penetrationDepth(const fcl::CollisionObjectd& a, const fcl::CollisionObjectd& b) {
  fcl::CollisionRequestd request(16, true);
  fcl::CollisionResultd result;
  fcl::collide(&a, &b, request, result);
  double depth = 0.0;
  for (std::size_t i = 0; i < result.numContacts(); ++i)
    depth = std::max(depth, result.getContact(i).penetration_depth);
  return depth;
}

}  // namespace

struct CollisionWorld::Impl {
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> objects;
  std::vector<std::shared_ptr<const MeshGeometry>> meshes;  // keep the BVHs alive
  // Grounds and half-spaces are not given to FCL: FCL 0.7's GJK crashes on half-spaces
  // (they have no support point), and a capsule's distance to n . x <= d has a closed form.
  std::vector<std::pair<Eigen::Vector3d, double>> planes;
};

CollisionWorld::CollisionWorld() : impl_(std::make_unique<Impl>()) {}
CollisionWorld::~CollisionWorld() = default;
CollisionWorld::CollisionWorld(CollisionWorld&&) noexcept = default;
CollisionWorld& CollisionWorld::operator=(CollisionWorld&&) noexcept = default;

void CollisionWorld::addSphere(const Eigen::Vector3d& center, double radius) {
  fcl::Transform3d T = fcl::Transform3d::Identity();
  T.translation() = center;
  impl_->objects.push_back(std::make_unique<fcl::CollisionObjectd>(std::make_shared<fcl::Sphered>(radius), T));
}

void CollisionWorld::addBox(const Eigen::Vector3d& center, const Eigen::Matrix3d& R, const Eigen::Vector3d& size) {
  fcl::Transform3d T = fcl::Transform3d::Identity();
  T.translation() = center;
  T.linear() = R;
  impl_->objects.push_back(
      std::make_unique<fcl::CollisionObjectd>(std::make_shared<fcl::Boxd>(size.x(), size.y(), size.z()), T));
}

void CollisionWorld::addGround(double z) { addPlane(Eigen::Vector3d::UnitZ(), z); }
void CollisionWorld::addPlane(const Eigen::Vector3d& n, double offset) { impl_->planes.emplace_back(n, offset); }

void CollisionWorld::addMesh(std::shared_ptr<const MeshGeometry> mesh) {
  impl_->objects.push_back(std::make_unique<fcl::CollisionObjectd>(mesh->impl().bvh));
  impl_->meshes.push_back(std::move(mesh));
}

bool CollisionWorld::empty() const { return impl_->objects.empty() && impl_->planes.empty(); }

double CollisionWorld::capsuleDistance(const Eigen::Isometry3d& pose, double radius, double length) const {
  double best = std::numeric_limits<double>::infinity();
  const Eigen::Vector3d half_axis = pose.linear().col(2) * (0.5 * length);
  for (const auto& [n, offset] : impl_->planes)
    best = std::min(best, std::min(n.dot(pose.translation() + half_axis), n.dot(pose.translation() - half_axis)) -
                              offset - radius);
  if (impl_->objects.empty()) return best;
  const fcl::CollisionObjectd link(std::make_shared<fcl::Capsuled>(radius, length), fcl::Transform3d(pose.matrix()));
  for (const auto& o : impl_->objects) {
    // FCL's unsigned query has closed forms for capsule-sphere and capsule-capsule (its
    // signed one runs GJK on every pair). Where the shapes touch it says only that.
    fcl::DistanceRequestd req;
    fcl::DistanceResultd res;
    fcl::distance(&link, o.get(), req, res);
    best = std::min(best, res.min_distance > 0.0 ? res.min_distance : -penetrationDepth(link, *o));
  }
  return best;
}

}  // namespace modsynth::geometry
