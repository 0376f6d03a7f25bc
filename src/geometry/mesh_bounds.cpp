#include "modsynth/geometry/mesh_bounds.hpp"

#include <stdexcept>

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

namespace modsynth::geometry {

std::pair<Eigen::Vector3d, Eigen::Vector3d> meshBounds(const std::string& file, double scale) {
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(file, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices);
  if (scene == nullptr) throw std::runtime_error(file + ": cannot read mesh: " + importer.GetErrorString());
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = Eigen::Vector3d::Constant(-1e300);
  unsigned count = 0;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    for (unsigned v = 0; v < mesh->mNumVertices; ++v, ++count) {
      const Eigen::Vector3d p(mesh->mVertices[v].x, mesh->mVertices[v].y, mesh->mVertices[v].z);
      lo = lo.cwiseMin(p * scale);
      hi = hi.cwiseMax(p * scale);
    }
  }
  if (count == 0) throw std::runtime_error(file + ": mesh has no vertices");
  return {lo, hi};
}

}  // namespace modsynth::geometry
