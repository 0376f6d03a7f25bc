#pragma once
// The task file (docs/TASK_FORMAT.md, version 1) as plain data.
#include <cmath>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "modsynth/model/catalog.hpp"

namespace modsynth::task {

struct Tolerance {
  double position = 0.001;  ///< m
  double angle_deg = 1.0;
};

struct Target {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  std::optional<Eigen::Vector3d> tip_axis;  ///< unit length once read
  std::optional<Eigen::Vector3d> rpy_deg;
  Tolerance tolerance;
};

enum class ObstacleType { Sphere, Box, Ground, Mesh, Halfspace, Cylinder };
const char* to_string(ObstacleType type);

struct Obstacle {
  ObstacleType type = ObstacleType::Sphere;
  /// sphere, box, cylinder; a mesh: where the file's origin goes
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  double radius = 0.0;                                ///< sphere, cylinder
  double length = 0.0;                                ///< cylinder: along its local z, centred
  Eigen::Vector3d size = Eigen::Vector3d::Zero();     ///< box: full edge lengths
  Eigen::Vector3d rpy_deg = Eigen::Vector3d::Zero();  ///< box, cylinder, mesh
  double z = 0.0;                                     ///< ground: solid below z
  /// halfspace: unit normal, pointing out of the solid; `center` is a point of its
  /// surface. Solid where normal . (x - center) < 0.
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  std::string file;                                   ///< mesh: resolved path
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();    ///< mesh: per axis of the file, > 0
  std::string where;  ///< `file:line:col: obstacles[i]` (`obstacles[i].file` for a mesh), for later messages
};

/// A ground or a halfspace: a plane n . x = offset with the solid on the side n . x < offset.
inline bool isPlane(const Obstacle& o) { return o.type == ObstacleType::Ground || o.type == ObstacleType::Halfspace; }
inline Eigen::Vector3d planeNormal(const Obstacle& o) {
  return o.type == ObstacleType::Ground ? Eigen::Vector3d::UnitZ() : o.normal;
}
inline double planeOffset(const Obstacle& o) { return o.type == ObstacleType::Ground ? o.z : o.normal.dot(o.center); }

struct IntRange {
  int min = 0;
  int max = 0;
};

struct RobotSpec {
  std::vector<std::string> modules;  ///< a fixed sequence, or empty when `dof` is set
  std::optional<IntRange> dof;
  std::vector<std::string> alphabet;  ///< empty: every module of the catalog
  std::map<std::string, int> stock;   ///< empty: no limit
  /// Start from the most joints (dof.max, or the modules given) and merge joints while
  /// the arm still solves (Whitman & Choset Sec. V).
  bool eliminate = false;
  /// `order: any`: actuators in any order from the base, not only by non-increasing
  /// continuous torque (a weak base yaw under a strong shoulder).
  bool any_order = false;
  /// rad: position limits of every joint, met with each module's (default: none).
  model::Range joint_limits{-2.0 * M_PI, 2.0 * M_PI};
  /// kg: load limits by module name, met with the catalog's `max_carried_mass`.
  std::map<std::string, double> max_carried_mass;
};

struct BaseGrid {
  std::vector<double> x, y, yaw_deg;
};

struct BaseSpec {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d rpy_deg = Eigen::Vector3d::Zero();
  std::optional<std::pair<Eigen::Vector3d, Eigen::Vector3d>> region;  ///< min, max
  std::optional<BaseGrid> grid;
  /// The name of this one placement when it is a grid's placement an earlier run chose
  /// (a warm start, joint elimination's merged arms): result.json's base_placement.
  std::string label;
};

struct ObjectiveWeights {
  double path = 500.0;
  double joints = 200.0;
  double torque = 20.0;
  double length = 1.0;
};

struct SolverSettings {
  int seeds = 8;
  double time_limit = 60.0;
  std::uint64_t rng_seed = 1;
  int threads = 0;  ///< 0: all cores
  /// Designs to keep: with more than 1, every candidate of the fewest joints is searched
  /// and the best `keep` by `rank` are written, design 1 the best.
  int keep = 1;
  /// How designs of the fewest joints rank: by the NLP's objective, or by the effort of
  /// their planned motion (Romiti et al.; then every such candidate is searched, keep 1
  /// too).
  enum class Rank { Objective, Effort };
  Rank rank = Rank::Objective;
  /// How a DoF level's candidates are searched: all of them in a race, or by a genetic
  /// search over sub-assemblies (for levels too large to enumerate); auto takes the race
  /// up to kRaceLimit candidates.
  enum class Search { Auto, Race, Genetic };
  Search search = Search::Auto;
  static constexpr int kRaceLimit = 2000;
  /// `race` on a level of more candidates than this is bad input: every contender of a
  /// level is built at once (about 150 kB each on a HEBI chain).
  static constexpr int kRaceMaximum = 20000;
  std::string search_where;  ///< `file:line:col: solver.search` when the task sets it
};

enum class PlannerKind { RrtConnect, RrtStar, None };
const char* to_string(PlannerKind kind);  ///< rrtconnect, rrtstar, none
/// The planner called `name` (as to_string spells it), or nullopt.
std::optional<PlannerKind> plannerKindFromString(const std::string& name);

/// Which torque of each actuator a timed motion may use: the continuous torque (the
/// default, what it can hold for good) or the peak torque (short bursts).
enum class TorqueLimit { Continuous, Peak };

/// An extension of format 1 (docs/TASK_FORMAT.md): how trajectories are planned.
struct PlanningSettings {
  PlannerKind planner = PlannerKind::RrtConnect;  ///< None: the NLP's waypoints only
  int iterations_per_segment = 2000;  ///< planner iterations per segment: the budget that shapes a path
  double time_per_segment = 10.0;     ///< s: a wall-clock cap per segment that only stops a planner
  int refine_rounds = 3;              ///< re-syntheses with via points when a segment fails
  int design_attempts = 3;            ///< designs planned per search before one is taken unplanned
  TorqueLimit torque_limit = TorqueLimit::Continuous;  ///< what the motion's timing holds (and the URDF's effort)
};

enum class OnInfeasible { Report, MaxSubtask, MultiDesign };
const char* to_string(OnInfeasible value);

/// What a task read from a CoBRA task file (docs/COBRA.md) keeps of it for its solution
/// files: a CoBRA solution names the task and its goals, and samples the motion at the
/// task's time step.
struct CobraTask {
  std::string id;                     ///< header.ID, e.g. simple/PTP_1
  std::string version = "2022";       ///< header.version
  double time_step = 0.01;            ///< s: header.timeStepSize
  std::vector<std::string> goal_ids;  ///< the goal of each target, in target order
  std::string module_set;             ///< the catalog's name, the solution's moduleSet
  /// A `pause` goal: the arm holds still for `duration` s after target `after` (-1:
  /// before the first), where the solution waits.
  struct Pause {
    std::string id;
    double duration = 0.0;
    int after = -1;
  };
  std::vector<Pause> pauses;  ///< in goal order
  /// A `returnTo` goal: target `target` (the pose of the goal it returns to) is reached
  /// in the joint state of target `to` (the trajectory's start: target 0).
  struct Return {
    int target = 0;
    int to = 0;
  };
  std::vector<Return> returns;
};

struct TaskSpec {
  int format = 1;
  std::optional<CobraTask> cobra;  ///< set when the task was read from a CoBRA task file
  std::string name;
  std::string name_where;    ///< where the name was read: `file:line:col: name`, or the file (its stem)
  std::string file;          ///< the task file as given
  std::string catalog_name;  ///< as written in the file
  model::Catalog catalog;    ///< loaded
  RobotSpec robot;
  model::Range link_length{0.0, 1.0};
  BaseSpec base;
  std::vector<Target> targets;
  std::vector<Obstacle> obstacles;
  double clearance = 0.02;
  double payload = 0.0;
  Eigen::Vector3d gravity{0.0, 0.0, -9.81};
  int waypoints_per_target = 4;
  ObjectiveWeights objective;
  SolverSettings solver;
  PlanningSettings planning;
  OnInfeasible on_infeasible = OnInfeasible::Report;
};

}  // namespace modsynth::task
