#pragma once
// Writes a design as URDF with urdfdom: one revolute joint per chain joint (axis z of
// the joint frame, limits +-2 pi since the actuators turn freely, effort = continuous
// torque, or the nominal peak torque where the catalog gives none, velocity = max
// speed); the masses and inertias of the modules on the links that carry them (each
// link's tube as a solid cylinder: kinematics/link_inertia.hpp); the task's payload as
// a point mass on a `payload` link fixed at the tool point; a visual solid for every housing, tube, bracket and end
// effector, named module_<K>_<part>_<i> with a material per part; a collision cylinder
// of radius `clearance` along every centre-line segment; and an `end_effector` link
// whose origin is the tool point and whose z axis is the tip axis.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "modsynth/model/chain.hpp"

namespace modsynth::urdf {

/// The name of the link whose origin is the tool point and whose z axis is the tip axis.
constexpr const char* kToolLink = "end_effector";
/// The link that carries the task's payload (a point mass at the tool point), when it has one.
constexpr const char* kPayloadLink = "payload";

struct UrdfOptions {
  std::string robot_name = "modsynth_design";
  double clearance = 0.02;  ///< collision cylinder radius
  /// The joints' effort is their peak torque (where a module gives one), not their
  /// continuous torque: what the motion is timed for.
  bool peak_effort = false;
  /// Planes n . x = offset with the solid below (grounds, half-spaces): the cylinders of
  /// the parts no joint moves relative to the world (model::Chain::fixedToMount) are cut
  /// where they come within `clearance` of one. The arm is mounted there: its base
  /// housing may touch it.
  std::vector<std::pair<Eigen::Vector3d, double>> planes;
};

/// The URDF text of `chain` with design vector `d`. Throws std::runtime_error if
/// urdfdom cannot export it.
std::string urdfText(const model::Chain& chain, const Eigen::VectorXd& d, const UrdfOptions& options);

}  // namespace modsynth::urdf
