#pragma once
// The files of an OUTDIR (../shared/spec/RESULT_FORMAT.md): result.json,
// design_K.urdf, design_K_trajectory.csv and design_K.svg.
#include <string>
#include <vector>

#include "modsynth/synth/synthesizer.hpp"
#include "modsynth/task/task_spec.hpp"
#include "modsynth/verify/design_check.hpp"

namespace modsynth::io {

/// One design as it is reported: the synthesized design and its independent check.
struct DesignReport {
  int id = 1;
  const synth::Design* design = nullptr;
  std::vector<verify::TargetCheck> checks;  ///< one per target the design claims to reach
};

struct RunInfo {
  int threads = 1;
  std::uint64_t rng_seed = 1;
  bool cancelled = false;
};

std::string resultJson(const task::TaskSpec& task, const synth::SynthSummary& summary,
                       const std::vector<DesignReport>& reports, const RunInfo& run);

/// `t,joint_1,...,joint_n`, one row per waypoint; t from the joints' speed limits.
std::string trajectoryCsv(const synth::Design& design);

/// Three orthographic views (top, front, side) of the design at each target, the
/// obstacles, the targets and the end-effector path.
std::string designSvg(const task::TaskSpec& task, const synth::Design& design);

/// Writes `text` to `path` through a temporary file, so no reader sees half a file.
void writeFileAtomically(const std::string& path, const std::string& text);

}  // namespace modsynth::io
