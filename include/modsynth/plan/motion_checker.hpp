#pragma once
// Validity of a design's states and of straight joint-space motions between them.
// A state is valid when every row of the WaypointModel that applies along a path holds
// (torque, obstacle and self clearance, with the solver's margins) and the arm's
// capsules clear every obstacle in FCL (meshes exactly). A motion is checked by
// conservative advancement: every clearance is 1-Lipschitz in the points of the arm,
// and a joint step dq moves any point by at most sum_j |dq_j| R_j (R_j: the length of
// the chain beyond joint j), so stepping by slack / (2 sum_j |dq_j| R_j) cannot pass
// over a collision. Torques are checked at steps of at most `torque_step` radians.
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "modsynth/constraints/waypoint_model.hpp"

namespace modsynth::plan {

struct MotionStats {
  long states_checked = 0;
};

class MotionChecker {
 public:
  /// `model` (and its scene) must outlive the checker; one checker per thread.
  MotionChecker(const constraints::WaypointModel& model, Eigen::VectorXd design,
                double torque_step = 0.5 * M_PI / 180.0);

  int numJoints() const { return model_.chain().numJoints(); }
  /// Smallest slack of the clearance rows (m, >= 0 when clear); -inf on a torque
  /// violation. With `with_fcl`, also FCL's distances of the arm's capsules. The rows
  /// are exact for spheres, boxes and the ground and conservative for meshes (their
  /// bounding box), so the planner searches with the rows alone and FCL re-checks the
  /// final path.
  double slack(const Eigen::VectorXd& q, bool with_fcl = false) const;
  bool valid(const Eigen::VectorXd& q, bool with_fcl = false) const { return slack(q, with_fcl) >= 0.0; }
  /// Whether the straight motion qa -> qb is valid everywhere.
  bool motionValid(const Eigen::VectorXd& qa, const Eigen::VectorXd& qb, MotionStats* stats = nullptr,
                   bool with_fcl = false) const;
  /// Length of the tool's path along the joint-space polyline `path`, each edge
  /// sampled at `samples` points.
  double toolPathLength(const std::vector<Eigen::VectorXd>& path, int samples = 16) const;

 private:
  const constraints::WaypointModel& model_;
  Eigen::VectorXd d_;
  double torque_step_;
  Eigen::VectorXd reach_;  // R_j per joint
  mutable std::unique_ptr<constraints::WaypointWorkspace> ws_;
};

}  // namespace modsynth::plan
