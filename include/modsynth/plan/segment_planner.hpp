#pragma once
// Joint-space planning between two configurations of a design with OMPL: the straight
// motion first, then RRTConnect (or RRT*), then shortcutting and B-spline smoothing,
// with every motion validated by MotionChecker. OMPL settings by name, as OMPL does.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "modsynth/plan/motion_checker.hpp"

namespace modsynth::plan {

struct PlanOptions {
  std::string planner = "rrtconnect";  ///< rrtconnect | rrtstar
  double time_per_segment = 1.0;       ///< seconds of planning per segment
  int simplify_steps = 200;            ///< shortcut attempts (a count, so runs repeat exactly)
  bool IsValid(std::string* why) const;
};

enum class SegmentStatus { Direct, Planned, Failed, InvalidStart, InvalidGoal };
const char* to_string(SegmentStatus status);

struct SegmentPlan {
  SegmentStatus status = SegmentStatus::Failed;
  std::vector<Eigen::VectorXd> path;  ///< from start to goal, inclusive; empty on failure
  double seconds = 0.0;
  long states_checked = 0;
  /// On failure: the explored state closest to the goal (for refining the task).
  Eigen::VectorXd closest;
  bool ok() const { return status == SegmentStatus::Direct || status == SegmentStatus::Planned; }
};

/// Plans from qa to qb within the joint bounds [-2 pi, 2 pi]. `via` is the path the
/// NLP found (intermediate waypoints, may be empty): tried first, motion by motion.
/// The path may end at qb + 2 pi k (the same pose), whichever wrap the planner reached.
SegmentPlan planSegment(const MotionChecker& checker, const Eigen::VectorXd& qa, const Eigen::VectorXd& qb,
                        const std::vector<Eigen::VectorXd>& via, const PlanOptions& options);

/// Seeds OMPL's random numbers; call once per process before planning.
void seedPlanner(std::uint64_t seed);

}  // namespace modsynth::plan
