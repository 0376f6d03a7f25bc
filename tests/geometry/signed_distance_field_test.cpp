// The mesh distance field against the exact signed distance of the same shape: the
// shipped cube mesh is a 0.2 m box centred at (0, -0.6, 0.1), so segmentBox and
// pointBoxSigned give the truth independently.
#include "modsynth/geometry/signed_distance_field.hpp"
#include "modsynth/geometry/triangle_mesh.hpp"

#include <random>

#include <gtest/gtest.h>

namespace modsynth::geometry {
namespace {

const std::string kCube = MODSYNTH_SOURCE_DIR "/data/tasks/meshes/cube.stl";

const MeshGeometry& cube() {
  static const MeshGeometry mesh(loadTriangleMesh(kCube, 1.0));
  return mesh;
}
const Eigen::Vector3d kCenter(0.0, -0.6, 0.1), kHalf(0.1, 0.1, 0.1);

TEST(SignedDistanceField, ValuesMatchTheExactBoxWithinHalfAVoxelDiagonal) {
  const SignedDistanceField f(cube());
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-0.2, 0.2);  // inside the grid (0.1 m of padding)
  int inside = 0;
  for (int i = 0; i < 500; ++i) {
    const Eigen::Vector3d p = kCenter + Eigen::Vector3d(u(rng), u(rng), u(rng));
    const double exact = pointBoxSigned(p - kCenter, kHalf, nullptr);
    EXPECT_NEAR(f.value(p), exact, 0.87 * f.voxel() + 1e-9) << p.transpose();
    inside += exact < -f.voxel();
  }
  EXPECT_GT(inside, 10);  // the sign is right deep inside, too
  EXPECT_LT(f.value(kCenter), -0.09);
}

TEST(SignedDistanceField, SegmentDistanceIsConservativeAndClose) {
  const SignedDistanceField f(cube());
  std::mt19937 rng(6);
  std::uniform_real_distribution<double> u(-0.6, 0.6);
  for (int i = 0; i < 300; ++i) {
    const Eigen::Vector3d a = kCenter + Eigen::Vector3d(u(rng), u(rng), u(rng));
    const Eigen::Vector3d b = kCenter + Eigen::Vector3d(u(rng), u(rng), u(rng));
    const double exact = segmentBox(a, b, kCenter, Eigen::Matrix3d::Identity(), kHalf).distance;
    const double field = f.segment(a, b).distance;
    EXPECT_LE(field, exact + 1e-9) << "not conservative";
    EXPECT_GE(field, exact - 2.5 * f.voxel()) << "too conservative";
  }
}

TEST(SignedDistanceField, BeyondTheGridTheValueIsALowerBound) {
  const SignedDistanceField f(cube());
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d p = kCenter + Eigen::Vector3d(u(rng), u(rng), u(rng));
    EXPECT_LE(f.value(p), pointBoxSigned(p - kCenter, kHalf, nullptr) + 0.87 * f.voxel() + 1e-9);
  }
}

TEST(SignedDistanceField, GradientPointsAwayFromTheMesh) {
  const SignedDistanceField f(cube());
  Eigen::Vector3d g;
  f.value(kCenter + Eigen::Vector3d(0.3, 0.0, 0.0), &g);
  EXPECT_GT(g.x(), 0.9);
  f.value(kCenter + Eigen::Vector3d(0.0, 0.0, -0.4), &g);  // beyond the grid
  EXPECT_LT(g.z(), -0.9);
}

TEST(TriangleMesh, UnreadableMeshIsAnErrorNamingTheFile) {
  try {
    loadTriangleMesh("/nonexistent/chassis.stl", 1.0);
    FAIL();
  } catch (const MeshError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/chassis.stl"), std::string::npos);
  }
}

TEST(TriangleMesh, PointDistanceMatchesTheExactBoxOutside) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  for (int i = 0; i < 100; ++i) {
    const Eigen::Vector3d p = kCenter + Eigen::Vector3d(u(rng), u(rng), u(rng));
    const double exact = pointBoxSigned(p - kCenter, kHalf, nullptr);
    if (exact > 0.0) {
      EXPECT_NEAR(cube().pointDistance(p), exact, 1e-6) << p.transpose();  // STL floats, GJK
    }
  }
}

}  // namespace
}  // namespace modsynth::geometry
