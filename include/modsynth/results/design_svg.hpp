#pragma once
// design_K.svg: three orthographic views (top, front, side) of a design at each of its
// target poses, with the obstacles (meshes as their triangles), the targets, the tool
// path, the base and joints marked, a scale bar per view and a legend.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "modsynth/model/chain.hpp"
#include "modsynth/scene/scene.hpp"
#include "modsynth/task/task_spec.hpp"

namespace modsynth::results {

/// The colour of task target `i` in every picture (SVG and HTML), as "#rrggbb".
const char* targetColour(int i);

/// The picture of `chain` with design vector `d` at joint angles `poses` (pose i shown in
/// the colour of target `pose_targets[i]`), the tool path along `path` (joint angles),
/// the task's obstacles and targets.
std::string designSvg(const task::TaskSpec& task, const scene::Scene& scene, const model::Chain& chain,
                      const Eigen::VectorXd& d, const std::vector<int>& pose_targets,
                      const std::vector<Eigen::VectorXd>& poses, const std::vector<Eigen::VectorXd>& path);

}  // namespace modsynth::results
