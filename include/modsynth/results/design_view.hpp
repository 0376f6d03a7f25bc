#pragma once
// design_K.html: a self-contained 3D view of one design. The robot is drawn from its
// URDF as written (links, visual solids, joint origins and axes) and moved through the
// trajectory rows; the page shows the obstacles (meshes included), the targets in the
// SVG's colours, each joint's axis and a 0.1 m grid. three.js is inlined, so the page
// needs no network. Opened with `#selftest` it renders a fixed sequence of frames and
// reports what it saw in <pre id="selftest"> (tests/external/html_view_check.js).
#include <string>
#include <vector>

#include "modsynth/results/trajectory_csv.hpp"
#include "modsynth/scene/scene.hpp"
#include "modsynth/task/task_spec.hpp"
#include "modsynth/urdf/urdf_model.hpp"

namespace modsynth::results {

/// Whether this build can write the view (three.js was compiled in).
bool designViewAvailable();

struct ViewInput {
  std::string title;
  const urdf::UrdfModel* robot = nullptr;
  std::string tool_link;         ///< the link whose origin is the tool point
  const TrajectoryRows* rows = nullptr;
  std::vector<int> target_rows;  ///< row of each target the design reaches
  std::vector<int> targets;      ///< which task target each of those rows is
};

/// The page; empty when !designViewAvailable().
std::string designHtml(const task::TaskSpec& task, const scene::Scene& scene, const ViewInput& in);

}  // namespace modsynth::results
