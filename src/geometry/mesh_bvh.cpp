#include "mesh_bvh.hpp"

#include <stdexcept>
#include <vector>

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

namespace modsynth::geometry::detail {

std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> loadMeshBvh(const std::string& file, double scale, Eigen::Vector3d* lo,
                                                         Eigen::Vector3d* hi) {
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(file, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices);
  if (scene == nullptr) throw std::runtime_error(file + ": cannot read mesh: " + importer.GetErrorString());
  auto bvh = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  bvh->beginModel();
  Eigen::Vector3d box_lo = Eigen::Vector3d::Constant(1e300), box_hi = Eigen::Vector3d::Constant(-1e300);
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    std::vector<fcl::Vector3d> points;
    std::vector<fcl::Triangle> tris;
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const Eigen::Vector3d p(scale * mesh->mVertices[v].x, scale * mesh->mVertices[v].y, scale * mesh->mVertices[v].z);
      points.push_back(p);
      box_lo = box_lo.cwiseMin(p), box_hi = box_hi.cwiseMax(p);
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f)
      if (mesh->mFaces[f].mNumIndices == 3)
        tris.emplace_back(mesh->mFaces[f].mIndices[0], mesh->mFaces[f].mIndices[1], mesh->mFaces[f].mIndices[2]);
    bvh->addSubModel(points, tris);
  }
  bvh->endModel();
  if (!(box_hi.array() >= box_lo.array()).all()) throw std::runtime_error(file + ": mesh has no vertices");
  if (lo) *lo = box_lo;
  if (hi) *hi = box_hi;
  return bvh;
}

}  // namespace modsynth::geometry::detail
