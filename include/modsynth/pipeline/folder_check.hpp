#pragma once
// The independent check of a written result folder (DESIGN.md, "Independence of
// checks"): every design's URDF and trajectory CSV are read back from the folder and
// checked against the task; result.json supplies only what its format promises (file
// names, modules, the joint angles of each target, how each segment was made: one that
// result.json calls failed is not verified, whatever its waypoints). `synth` runs it on
// the folder it is about to put in place; `verify` runs it on any folder.
#include <string>
#include <vector>

#include "modsynth/results/result_file.hpp"
#include "modsynth/scene/scene.hpp"
#include "modsynth/task/task_spec.hpp"
#include "modsynth/verify/design_check.hpp"
#include "modsynth/verify/motion_check.hpp"

namespace modsynth::pipeline {

struct TrajectoryVerdict {
  std::string file;
  int rows = 0;
  double min_clearance = 0.0;  ///< along the whole path (m); +inf without obstacles
  double limit_excess = 0.0;   ///< rad: farthest row outside a joint's limits (0 inside)
  bool ok = false;             ///< no penetration anywhere along the path, every row within the limits
  std::string why;             ///< the first problem, empty when ok
  double tool_path_length = 0.0;    ///< m, along the rows
  double target_tour_length = 0.0;  ///< m, straight from target to target in task order
  bool has_motion = false;
  double duration_s = 0.0;
  double effort = 0.0;  ///< integral of tau^T tau dt along the motion, inverse-dynamics torques (N^2 m^2 s)
  verify::MotionVerdict motion;  ///< the motion file's rows: limits (torque too), rest, same path
};

struct DesignVerdict {
  int id = 0;
  std::string urdf;                          ///< the file that was read
  std::vector<verify::TargetCheck> targets;  ///< in the order result.json lists them
  bool has_trajectory = false;
  TrajectoryVerdict trajectory;
  std::vector<verify::LoadCheck> loads;  ///< modules with a load limit; one over it fails every target
};

struct FolderVerdict {
  std::vector<DesignVerdict> designs;
  std::vector<bool> reached;    ///< per task target: some design reaches it, verified
  bool targets_ok = true;       ///< every target a design lists is verified
  bool trajectories_ok = true;  ///< every trajectory is verified along its whole length, and its motion
  /// Design 1 lists every target of the task, each verified, and its trajectory
  /// verifies: what `synth` calls solved and `verify` exits 0 on.
  bool first_design_solves = false;
  int reachedCount() const;
  bool everyTarget() const { return reachedCount() == static_cast<int>(reached.size()); }
  bool allOk() const { return everyTarget() && targets_ok && trajectories_ok; }
};

/// Checks `result`'s designs from the files in `folder`. Throws task::InputError when a
/// file is missing or malformed, or the result names a target the task does not have.
FolderVerdict checkFolder(const task::TaskSpec& task, const scene::Scene& scene, const std::string& folder,
                          const results::Result& result);

}  // namespace modsynth::pipeline
