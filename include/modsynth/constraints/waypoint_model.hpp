#pragma once
// The constraints of one waypoint (Whitman & Choset Sec. III with Campos et al.'s
// clearance constraints), as rows lower <= g(q, d) <= upper with their gradients with
// respect to the waypoint's joint angles q and the shared design vector d:
//   at a target:     position  |p - p_T| <= m tol (W&C Eq. 2), with 7 slab rows beside it
//                    tip axis  1 - z . n  <= 1 - cos(m tol)               (W&C Eq. 3)
//                    rotation  (3 - tr(R_T^T R)) / 2 <= 1 - cos(m tol)    (W&C Eq. 4)
//   at every waypoint: |tau_j| <= m_tau tau_cont,j                        (W&C Eq. 7)
//                    segment-obstacle distance >= clearance (+ radius)    (Campos Eq. 2)
//                    distance of non-adjacent segments >= 2 clearance     (Campos Eq. 3)
//   of the design:   max carried mass - carried mass >= margin           (Romiti Sec. III-D)
// The margins m < 1 keep the solver inside the tolerances, so an independent check of
// the written result passes. One model serves the least-squares seeder and the NLP.
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "modsynth/kinematics/chain_workspace.hpp"
#include "modsynth/model/chain.hpp"
#include "modsynth/scene/scene.hpp"
#include "modsynth/task/task_spec.hpp"

namespace modsynth::constraints {

/// How far inside each tolerance the solver aims: 10 % of the position and angle
/// tolerances is left for the written files' rounding (6 digits).
struct Margins {
  double position = 0.9;     ///< radius of the position ball, per tol
  double angle = 0.9;        ///< the cone's half-angle, per angle tolerance
  /// Fraction of the continuous torque the arm may need standing still: its timed
  /// motion uses up to plan::kTorqueMargin (0.98) of it, so some is left to accelerate.
  double torque = 0.95;
  double clearance = 2e-4;   ///< metres added to every clearance
  double carried_mass = 1e-4;  ///< kg kept below every load limit
};

/// The position rows: first kPositionSlabs slabs |n_k . e| <= tol about the target, n_k
/// the 3 axes and the 4 cube diagonals (a cube cut by an octahedron), then the ball row
/// |e| <= m tol that the task states (smoothed at e = 0). The slabs reach past the ball
/// and never bind where it holds: rows linear in the tool position, they guide Ipopt
/// from afar, where the ball's linearization does not hold (bench/README.md).
///
/// An NLP started inside the polytope |n_k . e| <= m kPositionInscribed tol, whose
/// corners lie on the ball, may solve for that target with the slabs at that bound and
/// without the ball row (DesignProblem::nearRows): as fast as linear rows, and inside
/// the ball wherever it ends. Every direction then gets 0.726 of the tolerance, the
/// ball 0.9 of it, so a start the seeder brings only into the ball keeps the ball.
constexpr int kPositionSlabs = 7;
constexpr int kPositionBallRow = kPositionSlabs;   ///< row index of the ball at a target
constexpr int kPositionRows = kPositionSlabs + 1;  ///< position rows at a target
constexpr double kPositionInscribed = 0.8068;  // 1 / sqrt(5 - 2 sqrt 3), rounded down (tests)
const Eigen::Vector3d& positionDirection(int k);  ///< n_k, k < kPositionSlabs: the axes first

/// How far a row may stray past its bound and still hold: Ipopt's constraint tolerance.
/// Every row's bound already sits inside the task's tolerance by a margin far larger.
constexpr double kRowSlack = 1e-7;

/// Rows of one waypoint; sized once for the largest waypoint, `count` says how many are live.
struct WaypointRows {
  int count = 0;
  Eigen::VectorXd value, lower, upper;
  Eigen::MatrixXd Jq;  ///< rows x numJoints
  Eigen::MatrixXd Jd;  ///< rows x numDesign
  /// Whether every live row is within its bounds, give or take `slack`.
  bool allHold(double slack = 0.0) const {
    return ((value.head(count).array() >= lower.head(count).array() - slack) &&
            (value.head(count).array() <= upper.head(count).array() + slack)).all();
  }
};

class WaypointModel;

/// Which rows WaypointModel::evaluate differentiates. The clearance rows' gradients are
/// most of an evaluation's cost, and most callers need few of them: the NLP its kept
/// rows, the seeder the rows it penalizes. Rows not chosen keep stale Jq/Jd rows.
struct RowGradients {
  enum class Which { None, All, Listed, Violated, Hinges };
  Which which = Which::All;
  const std::vector<int>* listed = nullptr;  ///< Listed: these rows, ascending
  static RowGradients none() { return {Which::None, nullptr}; }
  static RowGradients all() { return {Which::All, nullptr}; }
  static RowGradients only(const std::vector<int>& rows) { return {Which::Listed, &rows}; }
  /// The rows outside their bounds.
  static RowGradients violated() { return {Which::Violated, nullptr}; }
  /// As violated(), for a caller that reads only how far rows are violated (the
  /// seeder's hinges): a self-collision row that a cheap bound shows to hold may keep
  /// that lower bound as its value instead of the distance, and ws.kin has the torques
  /// only when there are torque rows, their gradients only when one is violated. The
  /// target rows get no gradient: the seeder measures the target from ws.kin itself.
  static RowGradients hinges() { return {Which::Hinges, nullptr}; }
};

/// Per-thread scratch for WaypointModel::evaluate.
struct WaypointWorkspace {
  explicit WaypointWorkspace(const WaypointModel& model);
  kinematics::ChainWorkspace kin;
  std::vector<Eigen::Matrix<double, 3, Eigen::Dynamic>> frame_Jq, frame_Jd;  ///< per endpoint frame
  std::vector<char> frame_J_ready;  ///< frame_J* of endpoint i computed in this evaluation
  Eigen::Matrix<double, 3, Eigen::Dynamic> axis_q, axis_d;  ///< tip-axis derivative, for the seeder
  std::vector<Eigen::Vector3d> box_lo, box_hi;  ///< per chain segment: its bounding box (hinges())
  WaypointRows rows;
};

enum class RowKind { Position, TipAxis, Rotation, Torque, Obstacle, SelfCollision, CarriedMass };

class WaypointModel {
 public:
  /// `chain`, `task` and `scene` must outlive the model.
  WaypointModel(const model::Chain& chain, const task::TaskSpec& task, const scene::Scene& scene, Margins margins = {});

  const model::Chain& chain() const { return chain_; }
  const task::TaskSpec& task() const { return task_; }
  const scene::Scene& scene() const { return scene_; }
  const Margins& margins() const { return margins_; }
  int numTargetRows(const task::Target& target) const;
  /// The slab bound of the polytope inscribed in the ball row's ball (see kPositionSlabs).
  double positionPolytopeSlab(const task::Target& target) const {
    return margins_.position * kPositionInscribed * target.tolerance.position;
  }
  /// Rows at every waypoint. The last numDesignOnlyRows() of them (clearance of parts
  /// that no joint moves relative to each other or to the world, and the load limits:
  /// a module's headroom in kg) depend on d alone;
  /// `with_design_only = false` leaves them out, so the NLP states them once.
  int numPathRows(bool with_design_only = true) const {
    return static_cast<int>(path_kinds_.size()) - (with_design_only ? 0 : design_only_rows_);
  }
  int maxRows() const { return kPositionRows + 2 + numPathRows(); }
  /// What row r of a waypoint is (target rows first when `target` is given).
  RowKind rowKind(const task::Target* target, int r) const;
  /// The chain segments (indices into chain().segments) path row r measures: {s, -1}
  /// for an obstacle row, {h, h2} for a self-collision row, {-1, -1} for a torque or a
  /// load row.
  std::pair<int, int> pathRowSegments(int r) const;

  /// Evaluates the rows of the waypoint at (q, d), with the gradients `which` asks for;
  /// `target` is null for an intermediate waypoint. Leaves FK, the tool Jacobians and
  /// torques (with their gradients unless `which` is none) in ws.kin. With
  /// `clearance_wanted` (one flag per path row), a clearance row not flagged is not
  /// measured and keeps its stale value (the motion checker's rows known to hold), and
  /// ws.kin holds FK only (and the torques when there are torque rows).
  void evaluate(WaypointWorkspace& ws, const Eigen::VectorXd& q, const Eigen::VectorXd& d,
                const task::Target* target, RowGradients which, bool with_design_only = true,
                const std::vector<char>* clearance_wanted = nullptr) const;
  /// The same with every row's gradient, or none.
  void evaluate(WaypointWorkspace& ws, const Eigen::VectorXd& q, const Eigen::VectorXd& d,
                const task::Target* target, bool gradients, bool with_design_only = true) const {
    evaluate(ws, q, d, target, gradients ? RowGradients::all() : RowGradients::none(), with_design_only);
  }

  /// A part fixed to the world (no joint or design variable moves it, so it has no
  /// row) that is closer to an obstacle than it may be: the candidate is infeasible.
  struct FixedClash {
    int segment = 0;   ///< index into chain().segments
    int module = -1;   ///< the module the part belongs to (index into chain().modules)
    int obstacle = 0;  ///< index into the task's obstacles
    double shortfall = 0.0;  ///< m: how much nearer than allowed (> 0)
  };
  std::vector<FixedClash> fixedClashes() const;

  /// The clearance a segment's centre line must keep from an obstacle. Parts no joint
  /// moves relative to the world (model::Chain::fixedToMount: the base, and what turns
  /// in place on the first joint's axis) may touch a ground or a halfspace, not go through it:
  /// that is the surface the arm is mounted on (docs/TASK_FORMAT.md).
  double requiredClearance(int segment, int obstacle) const;

  /// Frames whose origins end segments that move; index into WaypointWorkspace::frame_J*.
  const std::vector<int>& endpointFrames() const { return endpoint_frames_; }

 private:
  friend struct WaypointWorkspace;
  struct SegmentRef { int a, b; };           // indices into endpoint_frames_
  // A clearance row: obstacle rows name a moving segment and an obstacle, self rows
  // two chain segments.
  struct GeometryRow {
    RowKind kind;
    int first, second;
    double clearance = 0.0;  // obstacle rows: requiredClearance plus the margin
  };

  const model::Chain& chain_;
  const task::TaskSpec& task_;
  const scene::Scene& scene_;
  Margins margins_;
  std::vector<int> endpoint_frames_;
  std::vector<int> frame_slot_;              // frame -> slot in endpoint_frames_, or -1
  std::vector<SegmentRef> moving_segments_;  // segments with at least one moving end
  std::vector<int> moving_segment_index_;    // per moving segment: its index in chain().segments
  std::vector<int> constant_segments_;       // chain segment indices fixed to the world
  std::vector<int> torque_joints_;
  std::vector<GeometryRow> geometry_rows_;  // design-only rows last
  int design_only_geometry_ = 0;
  // Load rows (after every geometry row): the limit and the carried mass's constant gradient.
  struct LoadRow {
    model::CarriedLimit limit;
    Eigen::RowVectorXd gradient;
  };
  std::vector<LoadRow> load_rows_;
  int design_only_rows_ = 0;
  std::vector<RowKind> path_kinds_;
};

}  // namespace modsynth::constraints
