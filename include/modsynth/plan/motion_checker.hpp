#pragma once
// Validity of a design's states and of straight joint-space motions between them.
// A state is valid when every row of the WaypointModel that applies along a path holds
// (torque, obstacle and self clearance, with the solver's margins) and the arm's
// capsules clear every obstacle in FCL (meshes exactly). A motion is checked by
// conservative advancement: every clearance is 1-Lipschitz in the points it measures,
// and a joint step dq moves a point x by at most sum_j |dq_j| L_j(x) (L_j: the length of
// the centre line from joint j to x), so stepping each row by its slack over its own
// bound cannot pass over a collision. A row's bound counts only the joints that change
// it: for two parts of the arm, the joints between them; not a joint whose axis
// carries the part it is next to (a DH offset along the axis it turns about). Torques
// are checked at steps of at most `torque_step` radians.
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
  const model::Chain& chain() const { return model_.chain(); }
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
  /// Per path row (WaypointModel::pathRowSegments), per joint: how far the row's value
  /// can change per radian of that joint (m/rad), the Lipschitz bound the advancement
  /// steps by; zero for a joint that cannot change it and for torque rows.
  const Eigen::MatrixXd& rowLevers() const { return row_lever_; }
  /// Length of the tool's path along the joint-space polyline `path`, each edge
  /// sampled at `samples` points.
  double toolPathLength(const std::vector<Eigen::VectorXd>& path, int samples = 16) const;

 private:
  const constraints::WaypointModel& model_;
  Eigen::VectorXd d_;
  double torque_step_;
  // Along one motion: the t of the state, and per path row the t up to which it is known
  // to hold (its slack where it was measured over its rate) and whether to measure it.
  struct Advance {
    double t = 0.0;
    std::vector<double> holds_until, half;  ///< half: half the interval last measured
    std::vector<char> measure;
  };
  // Smallest slack of the rows measured (and FCL), and in *step the largest advance of t
  // that no row's bound forbids, given the rows' rates along the motion (null: no step).
  // With `advance`, only the rows with half of their interval used are measured.
  double slackAndStep(const Eigen::VectorXd& q, bool with_fcl, const Eigen::VectorXd* row_rate,
                      const Eigen::VectorXd* segment_rate, double* step, Advance* advance) const;
  Eigen::MatrixXd row_lever_;      // path rows x joints
  Eigen::MatrixXd segment_lever_;  // chain segments x joints: a segment against the world (FCL)
  mutable std::unique_ptr<constraints::WaypointWorkspace> ws_;
  mutable Advance advance_;
};

}  // namespace modsynth::plan
