#include "modsynth/geometry/triangle_mesh.hpp"

#include <cmath>
#include <filesystem>

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <fcl/narrowphase/distance.h>

#include "fcl_mesh.hpp"

namespace modsynth::geometry {

TriangleMesh loadTriangleMesh(const std::string& file, double scale, const MeshLimits& limits) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) throw MeshError(file + ": not a regular file");
  const auto bytes = std::filesystem::file_size(file, ec);
  if (ec) throw MeshError(file + ": cannot read mesh: " + ec.message());
  if (bytes > limits.max_file_bytes)
    throw MeshError(file + ": mesh file of " + std::to_string(bytes) + " bytes, more than the limit of " +
                    std::to_string(limits.max_file_bytes));
  Assimp::Importer importer;
  // ValidateDataStructure makes assimp itself refuse out-of-range indices and the like.
  const aiScene* scene =
      importer.ReadFile(file, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_ValidateDataStructure);
  if (scene == nullptr) throw MeshError(file + ": cannot read mesh: " + importer.GetErrorString());
  TriangleMesh out;
  out.lo = Eigen::Vector3d::Constant(INFINITY);
  out.hi = Eigen::Vector3d::Constant(-INFINITY);
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    const int first = static_cast<int>(out.vertices.size());
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const Eigen::Vector3d p(scale * double(mesh->mVertices[v].x), scale * double(mesh->mVertices[v].y),
                              scale * double(mesh->mVertices[v].z));
      if (!p.allFinite() || p.cwiseAbs().maxCoeff() > limits.max_coordinate)
        throw MeshError(file + ": vertex " + std::to_string(v) + " is not finite or beyond " +
                        std::to_string(limits.max_coordinate) + " m after scaling");
      out.vertices.push_back(p);
      out.lo = out.lo.cwiseMin(p), out.hi = out.hi.cwiseMax(p);
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines left by triangulation
      std::array<int, 3> tri{};
      for (int k = 0; k < 3; ++k) {
        if (face.mIndices[k] >= mesh->mNumVertices)
          throw MeshError(file + ": face " + std::to_string(f) + " names vertex " + std::to_string(face.mIndices[k]) +
                          " of " + std::to_string(mesh->mNumVertices));
        tri[k] = first + static_cast<int>(face.mIndices[k]);
      }
      out.triangles.push_back(tri);
      if (out.triangles.size() > limits.max_triangles)
        throw MeshError(file + ": more than " + std::to_string(limits.max_triangles) + " triangles");
    }
  }
  if (out.triangles.empty()) throw MeshError(file + ": mesh has no triangles");
  return out;
}

MeshGeometry::MeshGeometry(TriangleMesh mesh) : impl_(std::make_unique<Impl>()) {
  impl_->mesh = std::move(mesh);
  impl_->bvh = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  std::vector<fcl::Vector3d> points(impl_->mesh.vertices.begin(), impl_->mesh.vertices.end());
  std::vector<fcl::Triangle> tris;
  tris.reserve(impl_->mesh.triangles.size());
  for (const auto& t : impl_->mesh.triangles) tris.emplace_back(t[0], t[1], t[2]);
  impl_->bvh->beginModel();
  impl_->bvh->addSubModel(points, tris);
  impl_->bvh->endModel();
  impl_->object = std::make_unique<fcl::CollisionObjectd>(impl_->bvh);
}

MeshGeometry::~MeshGeometry() = default;

const TriangleMesh& MeshGeometry::mesh() const { return impl_->mesh; }

double MeshGeometry::pointDistance(const Eigen::Vector3d& p) const {
  // A point is a sphere of (almost) zero radius; a new one per query, since making a
  // CollisionObject writes into its geometry.
  fcl::Transform3d T = fcl::Transform3d::Identity();
  T.translation() = p;
  const fcl::CollisionObjectd point(std::make_shared<fcl::Sphered>(1e-9), T);
  fcl::DistanceRequestd req;
  fcl::DistanceResultd res;
  fcl::distance(&point, impl_->object.get(), req, res);
  return std::max(0.0, res.min_distance);
}

}  // namespace modsynth::geometry
