#pragma once
#include <string>

#include <Eigen/Core>

namespace modsynth::geometry {

/// The axis-aligned bounding box of every vertex of a mesh file (any format assimp
/// reads), scaled about the origin. Throws std::runtime_error naming the file when it
/// cannot be read or holds no vertex.
std::pair<Eigen::Vector3d, Eigen::Vector3d> meshBounds(const std::string& file, double scale);

}  // namespace modsynth::geometry
