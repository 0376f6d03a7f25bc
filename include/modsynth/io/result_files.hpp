#pragma once
// The files of an OUTDIR (../shared/spec/RESULT_FORMAT.md): result.json,
// design_K.urdf, design_K_trajectory.csv and design_K.svg.
#include <string>
#include <vector>

#include "modsynth/plan/refine.hpp"
#include "modsynth/synth/synthesizer.hpp"
#include "modsynth/task/task_spec.hpp"
#include "modsynth/verify/design_check.hpp"

namespace modsynth::io {

/// One design as it is reported: the synthesized design and its independent check.
struct DesignReport {
  int id = 1;
  const synth::Design* design = nullptr;
  std::vector<verify::TargetCheck> checks;  ///< per target reached; `target` indexes the input task
  std::vector<Eigen::VectorXd> q;           ///< the joint angles of each check
  const plan::PlannedTrajectory* trajectory = nullptr;  ///< null when not planned
  std::vector<int> segment_from, segment_to;  ///< per segment: input-task target or -1 (via point)
  double trajectory_clearance = 0.0;  ///< along the whole trajectory, from the URDF (m)
  bool trajectory_checked = false;
};

struct RunInfo {
  int threads = 1;
  std::uint64_t rng_seed = 1;
  bool cancelled = false;
  std::string method = "nlp";  ///< nlp | ga
};

/// `pipeline` (may be null) adds the refinement rounds and via points.
std::string resultJson(const task::TaskSpec& task, const synth::SynthSummary& summary,
                       const std::vector<DesignReport>& reports, const RunInfo& run,
                       const plan::PipelineResult* pipeline);

/// `t,joint_1,...,joint_n`, one row per state, times in seconds.
std::string trajectoryCsv(const model::Chain& chain, const std::vector<Eigen::VectorXd>& states,
                          const std::vector<double>& times);

/// Three orthographic views (top, front, side) of the design at each of `poses`, the
/// obstacles, the targets of `task` and the tool path through `path`.
std::string designSvg(const task::TaskSpec& task, const synth::Design& design, const std::vector<Eigen::VectorXd>& poses,
                      const std::vector<Eigen::VectorXd>& path);

/// Writes `text` to `path` through a temporary file, so no reader sees half a file.
void writeFileAtomically(const std::string& path, const std::string& text);

}  // namespace modsynth::io
