#pragma once
// Joint-space planning between two configurations of a design with OMPL: the NLP's own
// path first, then a straight motion to each 2 pi wrap of the goal, then RRTConnect (or
// RRT*), shortcutting and B-spline smoothing, with every motion validated by
// MotionChecker. Every budget counts work (planner iterations, shortcut attempts) and
// every random stream is seeded from the caller's seed, so the same inputs give the
// same path on any machine; a Termination only stops a planner early.
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "modsynth/plan/motion_checker.hpp"
#include "modsynth/run/termination.hpp"
#include "modsynth/task/task_spec.hpp"

namespace modsynth::plan {

struct PlanOptions {
  task::PlannerKind planner = task::PlannerKind::RrtConnect;  ///< RrtConnect or RrtStar
  int iterations_per_segment = 2000;  ///< planner iterations (OMPL termination-condition checks)
  double time_per_segment = 10.0;     ///< s: a wall-clock cap that only stops the planner
  int simplify_steps = 200;           ///< shortcut attempts
  /// rad: the longest motion the planner adds to its tree (OMPL's range; its default,
  /// a fifth of the joint box's diagonal, is 5.6 rad for 5 joints). Long motions into a
  /// narrow space are checked state by state until they fail: on the rover task, 0.5
  /// instead of the default took the planned segments from 28 s to 5 s.
  double range = 0.5;
  bool IsValid(std::string* why) const;
};

/// The task's planning settings as options (planner None is not a planner: callers skip planning).
PlanOptions planOptionsFromTask(const task::TaskSpec& task);

enum class SegmentStatus { Direct, Planned, Failed, InvalidStart, InvalidGoal };
const char* to_string(SegmentStatus status);

struct SegmentPlan {
  SegmentStatus status = SegmentStatus::Failed;
  std::vector<Eigen::VectorXd> path;  ///< from start to goal, inclusive; empty on failure
  double seconds = 0.0;
  long states_checked = 0;
  int iterations = 0;       ///< planner iterations spent (0 for a direct segment)
  bool stopped = false;     ///< the termination (or the per-segment cap) cut the planner short
  bool ok() const { return status == SegmentStatus::Direct || status == SegmentStatus::Planned; }
};

/// Plans from qa to qb within the joints' ranges (model::searchRange: +-2 pi, or a
/// limited joint's limits less their margin). `via` is the path the
/// NLP found (intermediate waypoints, may be empty): tried first, motion by motion.
/// The path may end at qb + 2 pi k (the same pose), whichever wrap the planner reached.
/// `seed` seeds every random stream of this segment (math::streamSeed).
SegmentPlan planSegment(const MotionChecker& checker, const Eigen::VectorXd& qa, const Eigen::VectorXd& qb,
                        const std::vector<Eigen::VectorXd>& via, const PlanOptions& options,
                        const run::Termination& termination, std::uint64_t seed);

}  // namespace modsynth::plan
