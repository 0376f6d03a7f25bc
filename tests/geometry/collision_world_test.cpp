// CollisionWorld (FCL) against closed forms: a capsule's distance to a sphere is its
// centre line's distance to the centre less both radii, whether apart or overlapping.
#include "modsynth/geometry/collision_world.hpp"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "modsynth/geometry/distance.hpp"

namespace modsynth::geometry {
namespace {

double closedForm(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double r, const Eigen::Vector3d& c, double rc) {
  return segmentPoint(a, b, c).distance - r - rc;
}

TEST(CollisionWorld, CapsuleToSphereApartAndOverlappingMatchesTheClosedForm) {
  const Eigen::Vector3d c(0.3, 0.7, 0.185);
  CollisionWorld world;
  world.addSphere(c, 0.12);
  const double r = 0.02;
  for (const double gap : {0.3, 0.05, 0.001, -0.001, -0.03, -0.1}) {
    // A segment across the sphere, its nearest point at distance 0.12 + r + gap from c.
    const Eigen::Vector3d n = Eigen::Vector3d(1.0, -2.0, 0.5).normalized();
    const Eigen::Vector3d t = n.cross(Eigen::Vector3d::UnitZ()).normalized();
    const Eigen::Vector3d mid = c + (0.12 + r + gap) * n;
    const Eigen::Vector3d a = mid - 0.2 * t, b = mid + 0.25 * t;
    const double d = world.capsuleDistance(segmentFrame(a, b), r, (b - a).norm());
    EXPECT_NEAR(d, closedForm(a, b, r, c, 0.12), 1e-9) << "gap " << gap;
  }
}

// The pair of a fuzzer finding: FCL's signed distance threw on it ("the origin is outside
// of the polytope") and leaked; the collision query gives the overlap.
TEST(CollisionWorld, TheFuzzersTouchingCapsuleAndSphereGiveTheirOverlap) {
  const Eigen::Vector3d c(0.30186680399999998858, 0.70241958699999995641, 0.18540768799999998717);
  CollisionWorld world;
  world.addSphere(c, 0.12);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() << 0.13885848874081657689, -0.95635804975595806177, 0.25709453664284120933,  //
      0.39104525976221071737, 0.29146403234132062243, 0.87300190301559088546,                //
      -0.909836207744076364, -0.020688125055656925166, 0.41445153704572024189;
  pose.translation() << 0.21311246963648916575, 0.419786690215957492, 0.13967017289968020055;
  const double r = 0.02, length = 0.34923100000000001364;
  const Eigen::Vector3d half = 0.5 * length * pose.linear().col(2);
  const double d = world.capsuleDistance(pose, r, length);
  EXPECT_NEAR(d, closedForm(pose.translation() - half, pose.translation() + half, r, c, 0.12), 1e-9);
}

TEST(CollisionWorld, BoxGroundAndNothing) {
  CollisionWorld empty;
  EXPECT_EQ(empty.capsuleDistance(Eigen::Isometry3d::Identity(), 0.02, 0.1), std::numeric_limits<double>::infinity());
  CollisionWorld world;
  world.addBox(Eigen::Vector3d(1.0, 0.0, 0.0), Eigen::Matrix3d::Identity(), Eigen::Vector3d(0.2, 0.2, 0.2));
  world.addGround(-0.5);
  // A vertical segment at x = 0.6: 0.3 from the box's face, 0.4 above the ground (its
  // lower end at z = -0.1), both less the radius.
  const Eigen::Vector3d a(0.6, 0.0, -0.1), b(0.6, 0.0, 0.1);
  EXPECT_NEAR(world.capsuleDistance(segmentFrame(a, b), 0.02, 0.2), 0.28, 1e-6);
  // Into the box by 0.05 beyond its face: overlapping, by about that much plus the radius.
  const Eigen::Vector3d a2(0.95, 0.0, -0.1), b2(0.95, 0.0, 0.1);
  const double inside = world.capsuleDistance(segmentFrame(a2, b2), 0.02, 0.2);
  EXPECT_LT(inside, 0.0);
  EXPECT_NEAR(inside, -0.07, 1e-3);
  world.addGround(0.0);  // now the ground is 0.1 above the lower end
  EXPECT_NEAR(world.capsuleDistance(segmentFrame(a, b), 0.02, 0.2), -0.12, 1e-12);
}

}  // namespace
}  // namespace modsynth::geometry
