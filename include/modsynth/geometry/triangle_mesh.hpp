#pragma once
// A triangle mesh read from a file (any format assimp reads) and made ready for
// distance queries; FCL's BVH stays inside the geometry area. One MeshGeometry serves
// both the exact FCL checks and the NLP's signed distance field.
#include <array>
#include <atomic>
#include <cstddef>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace modsynth::geometry {

/// A mesh that cannot be read or is not a valid surface; the message names the file.
class MeshError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The read was given up because `MeshLimits::stop` was set (a signal): not the file's fault.
class MeshReadStopped : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// What a mesh file may hold (docs/TASK_FORMAT.md, "Size limits").
struct MeshLimits {
  std::size_t max_file_bytes = 64u << 20;  ///< 64 MiB
  std::size_t max_triangles = 1000000;
  double max_coordinate = 1e4;             ///< m, after scaling
  /// s: assimp reads in a child process, stopped after this (assimp 5.2 loops forever
  /// on some malformed PLY files, and may crash on others).
  double max_read_seconds = 60.0;
  /// The reader's address space beyond what it maps when it starts: this plus
  /// `memory_per_byte` times the file's size (not under AddressSanitizer, whose shadow
  /// memory needs more than any limit).
  std::size_t memory_base = std::size_t(1) << 30;
  std::size_t memory_per_byte = 48;
  /// Set (by a signal handler) to give up at once: MeshReadStopped.
  const std::atomic<bool>* stop = nullptr;
};

struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> triangles;
  Eigen::Vector3d lo = Eigen::Vector3d::Zero(), hi = Eigen::Vector3d::Zero();  ///< bounding box
};

/// Where a mesh file's vertices go: each coordinate scaled by `scale`, then rotated
/// and moved (world = rotation * (scale .* file) + translation).
struct MeshPlacement {
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
};

/// Every mesh of `file`, placed by `placement`. Throws MeshError when the file cannot be
/// read, is too large, or holds no triangle, a non-finite or out-of-limit vertex, or a
/// face index out of range, or when the reader hangs or crashes on it.
TriangleMesh loadTriangleMesh(const std::string& file, const MeshPlacement& placement, const MeshLimits& limits = {});
/// The same, scaled alike in every axis and not moved.
TriangleMesh loadTriangleMesh(const std::string& file, double scale, const MeshLimits& limits = {});

/// A closed prism of `sides` sides about a cylinder of `radius` and `length` (its axis
/// the local z, centred at the origin), whose flat faces touch the cylinder: it holds
/// the cylinder, and is at most radius * (1 / cos(pi / sides) - 1) larger. Placed by
/// `rotation` and `translation`.
TriangleMesh cylinderPrism(double radius, double length, const Eigen::Matrix3d& rotation,
                           const Eigen::Vector3d& translation, int sides = 48);

/// A mesh with its bounding-volume hierarchy, for distance queries.
class MeshGeometry {
 public:
  explicit MeshGeometry(TriangleMesh mesh);
  ~MeshGeometry();
  const TriangleMesh& mesh() const;
  /// Unsigned distance from point p to the surface (m).
  double pointDistance(const Eigen::Vector3d& p) const;

  struct Impl;  // FCL's BVH; internal to the geometry area
  const Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace modsynth::geometry
