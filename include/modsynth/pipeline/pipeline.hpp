#pragma once
// From a task to its result folder (DESIGN.md, "The flow"): the scene, the candidate
// search with a strategy, planning and refinement, the files, their independent check
// from what was written, and the statuses. The CLI only parses, prints and maps exit
// codes; tests and `batch` call this directly.
#include <optional>
#include <string>

#include "modsynth/pipeline/refinement.hpp"
#include "modsynth/plan/segment_planner.hpp"
#include "modsynth/results/result_file.hpp"
#include "modsynth/run/progress.hpp"
#include "modsynth/run/termination.hpp"
#include "modsynth/synth/candidate_search.hpp"
#include "modsynth/synth/genetic_search.hpp"
#include "modsynth/task/task_spec.hpp"
#include "modsynth/urdf/urdf_writer.hpp"

namespace modsynth::pipeline {

enum class Method { Nlp, Ga };
const char* to_string(Method method);  ///< nlp, ga

/// The files of a design beyond those `verify` reads (result.json, the URDF, the
/// trajectory and motion CSVs, always written): `--files` chooses them.
struct ExtraFiles {
  bool picture = true;  ///< design_K.svg
  bool view = true;     ///< design_K.html (when the build has three.js)
  bool hrdf = true;     ///< design_K.hrdf (hebi-x designs)
  bool parts = true;    ///< design_K_parts.txt
};

/// `all`, `checked` (none of the extras) or a comma-separated list of `svg`, `html`,
/// `hrdf`, `parts`; nullopt for anything else.
std::optional<ExtraFiles> extraFilesFromString(const std::string& text);

struct Options {
  std::string out_dir;  ///< the result folder (replaced whole when the run is written)
  ExtraFiles extras;
  Method method = Method::Nlp;
  synth::SynthOptions synth;
  synth::GaOptions ga;
  plan::PlanOptions plan;
  RefinementOptions refine;
  bool eliminate = false;   ///< joint elimination (robot.eliminate, or --eliminate)
  std::string warm_start;   ///< an earlier result folder to start from (--warm-start); empty: none
  bool IsValid(std::string* why) const;
};

/// How a task's designs are written as URDF: the task's clearance as the collision
/// radius, its ground planes as mounting surfaces.
urdf::UrdfOptions designUrdfOptions(const task::TaskSpec& task, const std::string& robot_name);

/// The task's settings (solver, planning) as options; the caller adds out_dir and
/// overrides what its user asked for.
Options optionsFromTask(const task::TaskSpec& task);

struct Report {
  results::Result result;  ///< exactly what result.json says
  std::string out_dir;
  bool solved() const { return result.status == results::Status::Solved; }
};

/// What one shard of a task's search did (`modsynth synth --shard`): its rounds are in
/// options.synth.store.
struct ShardReport {
  bool stopped = false;  ///< the time limit or a signal stopped it: the merge runs what it lacks
  double time_s = 0.0;
};

/// Runs shard options.synth.shard of the task's first search (the one `run` makes first:
/// no joint elimination, no warm start) and nothing after it; writes nothing.
ShardReport runShard(const task::TaskSpec& task, const Options& options, const run::ProgressFn& progress,
                     const run::Termination& termination);

/// Runs `task` and writes options.out_dir. Bad input (a mesh, an output folder that holds
/// other files) throws task::InputError before anything is written. When `termination`
/// stops a stage, the best result so far is still checked and written.
Report run(const task::TaskSpec& task, const Options& options, const run::ProgressFn& progress,
           const run::Termination& termination);

}  // namespace modsynth::pipeline
