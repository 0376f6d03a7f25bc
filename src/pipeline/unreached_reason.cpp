#include "modsynth/pipeline/unreached_reason.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "modsynth/model/chain_builder.hpp"
#include "modsynth/model/reach_bound.hpp"
#include "modsynth/synth/assembly_space.hpp"
#include "modsynth/synth/candidates.hpp"

namespace modsynth::pipeline {

task::TaskSpec subtask(const task::TaskSpec& task, const std::vector<int>& targets) {
  task::TaskSpec out = task;
  out.targets.clear();
  for (const int t : targets) out.targets.push_back(task.targets.at(t));
  return out;
}

std::vector<UnreachedReason> provedUnreachable(const task::TaskSpec& task, const scene::Scene& scene) {
  // The farthest any candidate's tool can be from the target: a target beyond it for
  // every candidate is out of reach. A level too large to list has one bound that
  // holds for all its candidates (AssemblySpace::reachBound).
  std::vector<model::ReachBound> bounds;
  for (const int dof : synth::candidateLevels(task)) {
    const auto level = synth::levelCandidates(task, dof, task::SolverSettings::kRaceLimit);
    if (!level) {
      bounds.push_back(synth::AssemblySpace(task, dof).reachBound());
      continue;
    }
    for (const auto& c : *level)
      bounds.push_back(model::reachBound(model::buildChain(task.catalog, c.modules, c.chain_options)));
  }
  std::vector<UnreachedReason> out;
  for (int t = 0; bounds.empty() && t < static_cast<int>(task.targets.size()); ++t)
    out.push_back({t, "no-candidate", true,
                   "no module sequence keeps to the alphabet, the stock and every module's max_carried_mass",
                   {}});
  for (int t = 0; !bounds.empty() && t < static_cast<int>(task.targets.size()); ++t) {
    const task::Target& target = task.targets[t];
    const double tol = target.tolerance.position;
    double nearest = INFINITY, reach = 0.0;
    bool reachable = false;
    for (const auto& b : bounds) {
      const double d = b.baseDistance(target.position);
      reachable = reachable || d <= b.radius + tol;
      if (d - b.radius < nearest - reach) nearest = d, reach = b.radius;
    }
    if (!reachable) {
      out.push_back({t, "beyond-reach", true,
                     fmt::format("{:.3f} m from the nearest base point; no candidate reaches farther than {:.3f} m",
                                 nearest, reach),
                     {}});
      continue;
    }
    // The tool point ends the arm's centre line: it keeps `clearance` from every
    // obstacle, and may be `tol` from the target. For a mesh, the distance field's value
    // plus its interpolation error is an upper bound on the true distance. (A module
    // set's arm is its bodies' capsules, which need not hold the tool point.)
    if (!task.catalog.module_set_file.empty()) continue;
    for (int o = 0; o < static_cast<int>(scene.shapes().size()); ++o) {
      const scene::ObstacleShape& shape = scene.shapes()[o];
      double upper = scene::segmentDistance(target.position, target.position, shape).distance;
      if (shape.type == task::ObstacleType::Mesh) {
        if (shape.sdf->value(target.position) > 0.1) continue;  // beyond the field's grid: no bound
        upper = shape.sdf->value(target.position) + 0.87 * shape.sdf->voxel();
      }
      if (upper + tol < task.clearance) {
        out.push_back({t, "in-obstacle", true,
                       upper < 0.0 ? fmt::format("inside obstacle {} ({})", o, task::to_string(shape.type))
                                   : fmt::format("{:.4f} m from obstacle {} ({}); the tool keeps {:g} m", upper, o,
                                                 task::to_string(shape.type), task.clearance),
                       {}});
        break;
      }
    }
  }
  return out;
}

}  // namespace modsynth::pipeline
