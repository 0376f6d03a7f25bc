#pragma once
// Compiles a module sequence of a catalog into a Chain.
#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "modsynth/model/catalog.hpp"
#include "modsynth/model/chain.hpp"

namespace modsynth::model {

/// Where the base is: fixed, or free inside a box (each axis with min < max becomes a
/// design translation along the world axis).
struct BasePlacement {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d rpy = Eigen::Vector3d::Zero();  ///< radians, URDF convention
  bool free = false;
  Eigen::Vector3d region_min = Eigen::Vector3d::Zero();
  Eigen::Vector3d region_max = Eigen::Vector3d::Zero();
};

struct ChainOptions {
  Range link_length{0.0, 1.0};  ///< bounds on every variable link length (m)
  BasePlacement base;
  double payload = 0.0;  ///< kg at the tool point
  /// rad: limits for every joint (the task's `robot.joint_limits`), met with each
  /// module's own; the default limits nothing.
  Range joint_limits{-2.0 * M_PI, 2.0 * M_PI};
  /// kg: the task's load limits by module name (`robot.max_carried_mass`), met with
  /// each module's own (the lower holds).
  std::map<std::string, double> max_carried_mass;
};

/// Builds the chain of `modules` (names from `catalog`). Throws std::invalid_argument
/// naming the module when the sequence cannot be built (unknown name, end effector not
/// last, no joint, modules of another catalog's kind mixed in, a joint whose module's
/// limits and the options' do not overlap).
Chain buildChain(const Catalog& catalog, const std::vector<std::string>& modules,
                 const ChainOptions& options);

}  // namespace modsynth::model
