#pragma once
// result.json as plain data (docs/RESULT_FORMAT.md), with its writer and its reader.
// Everything a run reports is here, so the CLI prints from the same data it writes and
// `verify`, `batch --resume` and warm starts read what the file promises, nothing more.
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "modsynth/results/parts_list.hpp"

namespace modsynth::results {

enum class Status {
  Solved,      ///< every target and the whole trajectory verified from the written files
  Partial,     ///< ran to the end of its budgets; some targets (or the trajectory) not verified
  Infeasible,  ///< no target reached, and a check proves some target out of reach
  Timeout,     ///< no target reached, stopped by the time limit or a signal
  Exhausted,   ///< no target reached, nothing proved: the search spent its budgets or gave up on evidence
};
const char* to_string(Status status);
std::optional<Status> statusFromString(const std::string& name);

struct TargetResult {
  int target = 0;  ///< index in the task file's targets
  std::vector<double> q;
  double position_error = 0.0;   ///< m
  double angle_error_deg = 0.0;  ///< 0 when no orientation is asked
  double min_clearance = std::numeric_limits<double>::infinity();  ///< null in JSON without obstacles
  double max_torque_ratio = 0.0;
  /// The tool point and the tool's z axis at q, from the URDF (world frame).
  Eigen::Vector3d tool_position = Eigen::Vector3d::Zero(), tool_axis = Eigen::Vector3d::UnitZ();
};

struct SegmentResult {
  int from = 0, to = 0;  ///< target indices; -1 for a via point ("via" in JSON)
  std::string status;    ///< direct, planned, failed, invalid-start, invalid-goal
  int states = 0;
  double planning_time_s = 0.0;
  long states_checked = 0;
  std::string reason;  ///< for a segment not made: what its intended path breaks, when known
};

/// The timed trajectory (design_K_motion.csv), as checked from the file.
struct MotionResult {
  std::string file;
  double duration_s = 0.0;
  double max_speed_ratio = 0.0;         ///< peak |velocity| / speed limit over all joints and rows
  double max_acceleration_ratio = 0.0;  ///< peak |acceleration| / limit, between rows too
  /// Peak |inverse-dynamics torque| / continuous torque over the rows and between them,
  /// the joint (1-based, 0 without torque limits) and the time (s) where it is.
  double max_torque_ratio = 0.0;
  int max_torque_joint = 0;
  double max_torque_time_s = 0.0;
  bool limits_ok = false;               ///< no limit exceeded (torque included), at rest at both ends
  double effort = 0.0;  ///< integral of tau^T tau dt, inverse-dynamics torques from the URDF (N^2 m^2 s)
  double timing_s = 0.0;  ///< s the timing of the written motion took
};

struct NlpInfo {
  std::string status = "failed";
  int ipopt_status = 0;
  bool optimized = false;
  bool path_holds = true;  ///< every row at every waypoint (else at the targets only)
};

/// A module with a load limit: what it carries, from the URDF's masses (verify::LoadCheck).
struct LoadResult {
  int module = 0;  ///< 1-based, as parts.links
  std::string name;
  double carried_kg = 0.0, max_kg = 0.0;
};

struct DesignResult {
  int id = 1;
  int dof = 0;
  std::vector<std::string> modules;
  std::vector<std::pair<std::string, double>> parameters;  ///< in the chain's order
  std::string urdf;
  std::vector<std::string> joint_names;
  std::string tip_link;
  std::vector<TargetResult> targets;  ///< the targets it reaches, verified from the URDF
  /// The NLP's joint angles at every waypoint and the waypoint of each target of the
  /// task it solved (with via points), for warm starts; empty when not known.
  std::vector<std::vector<double>> waypoints;
  std::vector<int> target_waypoints;
  std::string trajectory;             ///< the CSV's file name
  int trajectory_rows = 0;
  bool trajectory_ok = false;  ///< every segment connected and the whole path verified
  std::string trajectory_reason;  ///< why not, the first problem the check found (empty when ok)
  double trajectory_min_clearance = std::numeric_limits<double>::infinity();
  std::vector<SegmentResult> segments;  ///< empty when not planned
  MotionResult motion;
  /// The tool's path along the trajectory, the straight tour through the targets it
  /// reaches in task order, and their ratio (0 here and null in result.json when the tour
  /// has no length).
  double tool_path_length = 0.0, target_tour_length = 0.0, path_length_ratio = 0.0;
  std::string picture;
  std::string view;        ///< design_K.html (empty: not written)
  std::string hrdf;        ///< design_K.hrdf (empty: the catalog has no HRDF elements)
  std::string cobra_solution;  ///< design_K.cobra.json (empty: not a CoBRA task)
  std::string parts_file;  ///< design_K_parts.txt
  PartsList parts;
  std::string base_placement;  ///< empty: a single placement (not written)
  NlpInfo nlp;
  double objective = 0.0;  ///< the NLP's objective at the design: the ranking among designs
  std::vector<LoadResult> loads;  ///< empty: no module has a load limit (not written)
};

/// Why a target is not reached (docs/RESULT_FORMAT.md, "unreached").
struct UnreachedResult {
  int target = 0;
  std::string reason;  ///< no-candidate, beyond-reach, in-obstacle, orientation, obstacles, torque, conflict, not-found
  bool proved = false;  ///< by a check (true) or only not found by the search (false)
  std::string detail;   ///< one sentence with the figures
  std::vector<int> conflicts;  ///< conflict: targets it cannot be reached together with
};

/// How hard the candidates with one number of joints were searched.
struct LevelResult {
  int dof = 0;
  int candidates = 0, skipped = 0, starts = 0, minima = 0, seen_once = 0;
  double new_minimum_chance = 1.0;
  std::string outcome;
  int unplannable = 0;  ///< designs reaching every target whose trajectory could not be planned
  std::string search = "race";  ///< race (every candidate) or genetic (drawn sub-assemblies)
  int screens = 0;   ///< kinematic classes screened before their members were searched
  int screened = 0;  ///< candidates whose class's screen reached no design (not searched)
};

/// A candidate given up before any start.
struct SkippedResult {
  std::vector<std::string> modules;
  std::string base_placement;
  std::string part;
  int obstacle = 0;
  double shortfall = 0.0;
};

/// One search of the run: the targets it was for, and its effort.
struct SearchResult {
  std::vector<int> targets;
  std::string outcome;  ///< solved, partial, infeasible, stopped (synth::SearchStatus)
  std::vector<LevelResult> levels;
  std::vector<SkippedResult> skipped;
};

/// One stage of joint elimination: joints `merged` (1-based) of `modules_before` became
/// one; the residuals are Algorithm 1's: sum over the targets of the squared tool
/// position error (m^2) plus 1 - cos of the tool axis error (docs/RESULT_FORMAT.md).
struct EliminationStage {
  int joints_before = 0, joints_after = 0;
  std::vector<int> merged;
  std::vector<std::string> modules_before, modules_after;
  double residual_at_merge = 0.0, residual_after_elimination = 0.0, residual_after_reoptimization = 0.0;
  bool from_seed = false;  ///< the re-optimized design came from the merged arm's seed
  bool verified = false;   ///< targets and trajectory checked from the stage's URDF
  double elimination_time_s = 0.0, reoptimization_time_s = 0.0;
};

/// A warm start from an earlier result folder.
struct WarmStartResult {
  std::string from;
  bool used = false;   ///< the seed solved the task; else it was searched from scratch
  std::string detail;
};

struct RefinementResult {
  int round = 0;
  int failed_segments = 0;
  std::vector<Eigen::Vector3d> added_via_points;
  std::string note;  ///< empty: not written
};

struct Result {
  int format = 1;
  std::string task;
  Status status = Status::Infeasible;
  double time_s = 0.0;
  std::string on_infeasible = "report";
  std::vector<DesignResult> designs;
  std::vector<int> unreached_targets;
  std::vector<UnreachedResult> unreached;  ///< a reason for each unreached target, in order
  bool cover_complete = false;  ///< multi-design: the designs together reach every target
  int seeds_started = 0, seeds_converged = 0;
  int candidates_tried = 0;
  double seeding_time_s = 0.0, nlp_time_s = 0.0;
  double nlp_longest_time_s = 0.0;  ///< the longest start's NLP: one slow solve shows here
  int nlp_solves = 0, nlp_iterations = 0;  ///< Ipopt runs of the search and their iterations
  std::string method = "nlp";
  std::uint64_t rng_seed = 1;
  int threads = 1;
  std::vector<Eigen::Vector3d> via_points;
  std::vector<RefinementResult> refinement;
  std::vector<SearchResult> searches;
  std::vector<EliminationStage> elimination;  ///< empty: no elimination asked
  std::optional<WarmStartResult> warm_start;
  bool time_limited = false;  ///< a wall-clock limit cut some stage short
  bool cancelled = false;     ///< a signal (Ctrl-C, SIGTERM) stopped the run
};

/// The JSON text of `result` (times rounded to what a reader needs).
std::string resultJson(const Result& result);

/// Reads result.json text; `file` names it in messages. Throws task::InputError with
/// one line naming the file and the field when it is not a result of this format.
Result parseResultJson(const std::string& text, const std::string& file);

}  // namespace modsynth::results
