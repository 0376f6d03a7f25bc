#pragma once
// The independent re-check of a design (DESIGN.md, "Independence of checks"): FK from
// the URDF as urdfdom reads it, clearance with FCL against the task's obstacles, static
// and inverse-dynamics torques from the URDF's masses and inertias (the payload is the
// URDF's `payload` link; a file without one gets the task's payload at the tool)
// against the catalog's continuous torques, joint angles against the URDF's limits.
// Nothing here reads solver state.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "modsynth/scene/scene.hpp"
#include "modsynth/task/task_spec.hpp"
#include "modsynth/urdf/urdf_model.hpp"

namespace modsynth::verify {

struct PoseCheck {
  double position_error = 0.0;   ///< m
  double angle_error_deg = 0.0;  ///< tip axis or full orientation, 0 when none is asked
  double min_clearance = 0.0;    ///< centre-line distance to obstacles less clearance; +inf without obstacles
  double max_torque_ratio = 0.0; ///< max |tau| / continuous torque; 0 without masses
  double joint_limit_excess = 0.0;  ///< rad: how far a joint lies outside the URDF's limits (0 inside)
  Eigen::Vector3d tool_position = Eigen::Vector3d::Zero();  ///< the tip link's origin
  Eigen::Vector3d tool_axis = Eigen::Vector3d::UnitZ();     ///< its z axis
};

/// A module's load (Romiti et al.'s load capacity): what it carries against its limit.
struct LoadCheck {
  int module = 0;         ///< index into the modules
  double carried = 0.0;   ///< kg: every module after it and the payload, from the URDF's masses
  double max_mass = 0.0;  ///< kg: the catalog's max_carried_mass, or the task's when lower
  bool ok() const { return carried <= max_mass; }
};

/// Whether every load is within its limit.
bool loadsHold(const std::vector<LoadCheck>& loads);

struct TargetCheck {
  int target = 0;
  PoseCheck pose;
  bool reached = false;  ///< within tolerance, clear of obstacles, within torque, joint and load limits
};

class DesignChecker {
 public:
  /// `modules` names the actuators of each joint in order (as result.json lists them).
  /// The scene's FCL world is built from the task alone. Throws std::runtime_error when
  /// the URDF and the modules do not fit together.
  DesignChecker(const task::TaskSpec& task, const scene::Scene& scene, urdf::UrdfModel urdf,
                const std::vector<std::string>& modules, const std::string& tip_link);

  int numJoints() const { return urdf_.numRevolute(); }
  /// Tool pose error against `target` (position only when target is null), clearance
  /// and torques at configuration q.
  PoseCheck check(const Eigen::VectorXd& q, const task::Target* target) const;
  TargetCheck checkTarget(int target, const Eigen::VectorXd& q) const;
  /// Smallest clearance along the piecewise-linear joint path through `states`, by
  /// conservative advancement: a joint step dq moves any point of the arm by at most
  /// sum_j |dq_j| R_j, with R_j bounded from the URDF (joint offsets and cylinder
  /// extents beyond joint j), so steps of clearance / (sum_j |dq_j| R_j) miss nothing.
  /// Through a penetration it samples at steps of 1 mm of that sweep (or a tenth of the
  /// depth) and returns the deepest (negative) clearance found.
  double trajectoryClearance(const std::vector<Eigen::VectorXd>& states) const;
  /// Length of the tool point's path along the piecewise-linear joint path through
  /// `states`, summed over joint steps of at most 0.005 rad (m).
  double toolPathLength(const std::vector<Eigen::VectorXd>& states) const;
  /// Per joint: the URDF's velocity limit, and the catalog's acceleration limit of the
  /// joint's module (the model's defaults where either gives none).
  const Eigen::VectorXd& speedLimits() const { return speed_; }
  /// Per joint: the URDF's position limits (+-inf for a joint whose file gives none).
  const Eigen::VectorXd& lowerLimits() const { return lower_; }
  const Eigen::VectorXd& upperLimits() const { return upper_; }
  /// How far (rad) the farthest joint of q, or of any of `states`, lies outside its
  /// limits; 0 when all are inside.
  double limitExcess(const Eigen::VectorXd& q) const;
  double limitExcess(const std::vector<Eigen::VectorXd>& states) const;
  /// The static torques (N m) that hold the arm still at q.
  Eigen::VectorXd staticTorques(const Eigen::VectorXd& q) const;
  /// The joint torques (N m) that move the arm with (q, dq, ddq): inverse dynamics
  /// (kinematics::newtonEuler) on the URDF's links, plus each actuator's rotor inertia
  /// from the catalog times its joint acceleration.
  Eigen::VectorXd torques(const Eigen::VectorXd& q, const Eigen::VectorXd& dq, const Eigen::VectorXd& ddq) const;
  /// Per joint: the motion's torque limit (0: none), the catalog's continuous torque or,
  /// with the task's planning.torque_limit peak, its peak torque where it gives one.
  const Eigen::VectorXd& torqueLimits() const { return motion_torque_; }
  /// Romiti et al.'s effort along a timed motion: the integral of tau^T tau dt with tau
  /// the inverse-dynamics torques at each row, by the trapezoid rule (N^2 m^2 s).
  double effort(const std::vector<double>& t, const std::vector<Eigen::VectorXd>& q,
                const std::vector<Eigen::VectorXd>& qd, const std::vector<Eigen::VectorXd>& qdd) const;
  const Eigen::VectorXd& accelerationLimits() const { return acceleration_; }
  /// Every module with a load limit. A module's mass is its catalog's, but a link's
  /// (which follows its length) is what the URDF's masses between two joints leave after
  /// the others there; with two links there the rest is counted after both (an upper
  /// bound on the load of a module between them).
  const std::vector<LoadCheck>& loads() const { return loads_; }

 private:
  double clearanceAt(const std::vector<Eigen::Isometry3d>& poses) const;
  Eigen::VectorXd torquesAt(const std::vector<Eigen::Isometry3d>& poses, const Eigen::VectorXd& dq,
                            const Eigen::VectorXd& ddq) const;
  void checkLoads(const std::vector<std::string>& modules);
  const task::TaskSpec& task_;
  const geometry::CollisionWorld& world_;
  urdf::UrdfModel urdf_;
  int tip_ = -1;
  Eigen::VectorXd continuous_torque_;      // per joint, 0 = no limit
  Eigen::VectorXd motion_torque_;          // per joint, 0 = no limit
  Eigen::VectorXd rotor_inertia_;          // per joint, the catalog's (the URDF has no field for it)
  bool urdf_payload_ = false;              // the URDF has a payload link
  Eigen::VectorXd speed_, acceleration_, lower_, upper_;
  Eigen::VectorXd reach_;                  // R_j per revolute joint
  std::vector<LoadCheck> loads_;
};

}  // namespace modsynth::verify
