// The mesh distance field against the exact signed distance of the same shape: the
// shipped cube mesh is a 0.2 m box centred at (0, -0.6, 0.1), so segmentBox and
// pointBoxSigned give the truth independently.
#include "modsynth/geometry/signed_distance_field.hpp"
#include "modsynth/geometry/triangle_mesh.hpp"

#include <unistd.h>

#include <atomic>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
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

namespace modsynth::geometry {
namespace {

// Bad mesh files, as a careful user's fuzzer found them: each is refused with a
// MeshError naming the file, never read out of bounds or accepted.
class BadMesh : public ::testing::Test {
 protected:
  std::string write(const std::string& name, const std::string& bytes) {
    const std::string path = (std::filesystem::temp_directory_path() / ("modsynth_mesh_" + name)).string();
    std::ofstream(path, std::ios::binary) << bytes;
    files_.push_back(path);
    return path;
  }
  void expectRefused(const std::string& path, const std::string& words) {
    try {
      loadTriangleMesh(path, 1.0);
      FAIL() << path << " was accepted";
    } catch (const MeshError& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  }
  ~BadMesh() override {
    for (const auto& f : files_) std::filesystem::remove(f);
  }
  std::vector<std::string> files_;
};

const char* kTriangleStl = "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex %s\nendloop\nendfacet\nendsolid t\n";

std::string stlWithThirdVertex(const char* v) {
  char buf[256];
  std::snprintf(buf, sizeof buf, kTriangleStl, v);
  return buf;
}

TEST_F(BadMesh, EmptyFile) { expectRefused(write("empty.stl", ""), "cannot read mesh"); }
TEST_F(BadMesh, RandomBytes) { expectRefused(write("random.stl", std::string("\x7f\x01\xfe\x00\x13garbage", 12)), "mesh"); }
TEST_F(BadMesh, NotAMeshAtAll) { expectRefused(write("passwd.txt", "root:x:0:0:root:/root:/bin/bash\n"), "cannot read mesh"); }
// A binary STL of one triangle whose third vertex has coordinate x = `x`.
std::string binaryStl(float x) {
  std::string s(80, ' ');
  const std::uint32_t count = 1;
  s.append(reinterpret_cast<const char*>(&count), 4);
  const float data[12] = {0, 0, 1, 0, 0, 0, 1, 0, 0, x, 1, 0};
  s.append(reinterpret_cast<const char*>(data), sizeof data);
  s.append(2, '\0');
  return s;
}

TEST_F(BadMesh, NanVertex) { expectRefused(write("nan.stl", binaryStl(NAN)), "not finite"); }
TEST_F(BadMesh, InfiniteVertex) { expectRefused(write("inf.stl", binaryStl(INFINITY)), "not finite"); }
TEST_F(BadMesh, HugeVertex) { expectRefused(write("huge.stl", stlWithThirdVertex("1e308 1 0")), "not finite or beyond"); }
TEST_F(BadMesh, FaceIndexOutOfRange) {
  expectRefused(write("bad.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                                 "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
                                 "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n"),
                "");
}
TEST_F(BadMesh, LargerThanTheLimit) {
  MeshLimits small;
  small.max_file_bytes = 10;
  const std::string path = write("big.stl", stlWithThirdVertex("0 1 0"));
  EXPECT_THROW(loadTriangleMesh(path, 1.0, small), MeshError);
  EXPECT_NO_THROW(loadTriangleMesh(path, 1.0));
}

TEST(SignedDistanceField, NonFiniteQueriesAreDeepInsideNotACrash) {
  const SignedDistanceField f(cube());
  Eigen::Vector3d g;
  EXPECT_EQ(f.value(Eigen::Vector3d(NAN, 0, 0), &g), SignedDistanceField::kUnknown);
  EXPECT_TRUE(g.isZero());
  EXPECT_EQ(f.segment(Eigen::Vector3d(1e308, 0, 0) * 10.0, Eigen::Vector3d::Zero()).distance,
            SignedDistanceField::kUnknown);
}

TEST(SignedDistanceField, AVeryLongSegmentThroughTheMeshStillFindsIt) {
  // A 2 km segment through the cube's centre: sampled at half a voxel it would take
  // millions of samples; the distance bound skips the empty stretches.
  const SignedDistanceField f(cube());
  const Eigen::Vector3d a = kCenter - Eigen::Vector3d(1000, 0, 0), b = kCenter + Eigen::Vector3d(1000, 0, 0);
  EXPECT_LT(f.segment(a, b).distance, -0.05);
  const Eigen::Vector3d c = kCenter + Eigen::Vector3d(0, 0.3, 0);  // passes 0.2 m from the face
  const double exact = segmentBox(a + (c - kCenter), b + (c - kCenter), kCenter, Eigen::Matrix3d::Identity(), kHalf).distance;
  const double field = f.segment(a + (c - kCenter), b + (c - kCenter)).distance;
  EXPECT_LE(field, exact + 1e-9);
  EXPECT_GT(field, exact - 2.0 * f.safety());
}

// What a mesh file claims is held against what it holds before a reader allocates, and a
// stop flag ends the read (and the distance field) at once.
TEST(TriangleMesh, AHeaderClaimingMoreThanTheFileHoldsIsRefused) {
  const auto dir = std::filesystem::temp_directory_path() / ("modsynth_mesh_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string header = "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n"
                             "property float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\n"
                             "end_header\n";
  std::ofstream(dir / "short.ply", std::ios::binary) << header << std::string(20, '\0');  // 3 * 12 + 1 bytes claimed
  try {
    (void)loadTriangleMesh((dir / "short.ply").string(), 1.0);
    ADD_FAILURE() << "accepted";
  } catch (const MeshError& e) {
    EXPECT_NE(std::string(e.what()).find("more elements than the file's"), std::string::npos) << e.what();
  }
  std::string huge = header;
  huge.replace(huge.find("vertex 3"), 8, "vertex 2000000000");
  std::ofstream(dir / "huge.ply", std::ios::binary) << huge << std::string(20, '\0');
  EXPECT_THROW((void)loadTriangleMesh((dir / "huge.ply").string(), 1.0), MeshError);
  std::filesystem::remove_all(dir);
}

TEST(TriangleMesh, TheReaderHasAMemoryLimit) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "no address-space limit under AddressSanitizer";
#endif
  // A binary STL of 200,000 small triangles (10 MB): its vertices alone take 7 MB.
  const auto file = std::filesystem::temp_directory_path() / ("modsynth_big_" + std::to_string(::getpid()) + ".stl");
  {
    std::ofstream out(file, std::ios::binary);
    const std::uint32_t count = 200000;
    out << std::string(80, ' ');
    out.write(reinterpret_cast<const char*>(&count), 4);
    for (std::uint32_t i = 0; i < count; ++i) {
      const float x = 1e-5f * static_cast<float>(i);
      const float facet[12] = {0, 0, 1, x, 0, 0, x, 0.01f, 0, x, 0, 0.01f};
      out.write(reinterpret_cast<const char*>(facet), sizeof facet);
      out.write("\0\0", 2);
    }
  }
  MeshLimits starved;  // 1 MB beyond what the reader maps
  starved.memory_base = 1 << 20;
  starved.memory_per_byte = 0;
  EXPECT_THROW((void)loadTriangleMesh(file.string(), 1.0, starved), MeshError);
  EXPECT_NO_THROW((void)loadTriangleMesh(file.string(), 1.0));  // the default leaves room
  std::filesystem::remove(file);
}

TEST(TriangleMesh, AStopFlagEndsTheReadAndTheDistanceField) {
  std::atomic<bool> stop{true};
  MeshLimits limits;
  limits.stop = &stop;
  EXPECT_THROW((void)loadTriangleMesh(kCube, 1.0, limits), MeshReadStopped);
  const MeshGeometry mesh(loadTriangleMesh(kCube, 1.0));
  EXPECT_THROW(SignedDistanceField(mesh, 40, &stop), MeshReadStopped);
}

}  // namespace
}  // namespace modsynth::geometry
