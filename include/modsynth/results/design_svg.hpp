#pragma once
// design_K.svg: three orthographic views (top, front, side) of a design at each of its
// target poses, with the obstacles, the targets and the tool path.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "modsynth/model/chain.hpp"
#include "modsynth/task/task_spec.hpp"

namespace modsynth::results {

/// The picture of `chain` with design vector `d` at joint angles `poses`, the tool path
/// along `path` (joint angles), the task's obstacles and targets.
std::string designSvg(const task::TaskSpec& task, const model::Chain& chain, const Eigen::VectorXd& d,
                      const std::vector<Eigen::VectorXd>& poses, const std::vector<Eigen::VectorXd>& path);

}  // namespace modsynth::results
