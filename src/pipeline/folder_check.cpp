#include "modsynth/pipeline/folder_check.hpp"

#include <algorithm>
#include <filesystem>
#include <sstream>

#include <fmt/format.h>

#include "modsynth/results/trajectory_csv.hpp"
#include "modsynth/task/input_error.hpp"
#include "modsynth/task/text_file.hpp"
#include "modsynth/urdf/urdf_model.hpp"

namespace modsynth::pipeline {
namespace fs = std::filesystem;

int FolderVerdict::reachedCount() const { return static_cast<int>(std::count(reached.begin(), reached.end(), true)); }

namespace {

std::string endName(int target) { return target < 0 ? "a via point" : "target " + std::to_string(target); }


}  // namespace

FolderVerdict checkFolder(const task::TaskSpec& task, const scene::Scene& scene, const std::string& folder,
                          const results::Result& result) {
  FolderVerdict out;
  out.reached.assign(task.targets.size(), false);
  for (const auto& d : result.designs) {
    DesignVerdict dv;
    dv.id = d.id;
    const fs::path urdf_path = fs::path(folder) / d.urdf;
    dv.urdf = urdf_path.string();
    urdf::UrdfModel model;
    try {
      model = urdf::readUrdf(task::readFolderFile(folder, d.urdf, "URDF", task::FileLimits::urdf));
    } catch (const std::runtime_error& e) {
      if (dynamic_cast<const task::InputError*>(&e)) throw;
      throw task::InputError(urdf_path.string() + ": " + e.what());
    }
    std::unique_ptr<verify::DesignChecker> checker;
    try {
      checker = std::make_unique<verify::DesignChecker>(task, scene, std::move(model), d.modules, d.tip_link);
    } catch (const std::runtime_error& e) {
      throw task::InputError(urdf_path.string() + ": " + e.what());
    }
    dv.loads = checker->loads();
    for (const auto& t : d.targets) {
      if (t.target < 0 || t.target >= static_cast<int>(task.targets.size()))
        throw task::InputError(folder + ": design " + std::to_string(d.id) + " names target " +
                               std::to_string(t.target) + ", which the task does not have");
      if (static_cast<int>(t.q.size()) != checker->numJoints())
        throw task::InputError(folder + ": design " + std::to_string(d.id) + ", target " + std::to_string(t.target) +
                               ": " + std::to_string(t.q.size()) + " joint angles for " +
                               std::to_string(checker->numJoints()) + " joints");
      const verify::TargetCheck c =
          checker->checkTarget(t.target, Eigen::Map<const Eigen::VectorXd>(t.q.data(), Eigen::Index(t.q.size())));
      out.reached[t.target] = out.reached[t.target] || c.reached;
      out.targets_ok = out.targets_ok && c.reached;
      dv.targets.push_back(c);
    }
    if (!d.trajectory.empty()) {
      const fs::path csv = fs::path(folder) / d.trajectory;
      const auto rows = results::parseTrajectoryCsv(task::readFolderFile(folder, d.trajectory, "trajectory", task::FileLimits::motion), csv.string(), checker->numJoints());
      TrajectoryVerdict& tv = dv.trajectory;
      dv.has_trajectory = true;
      tv.file = csv.string();
      tv.rows = static_cast<int>(rows.q.size());
      tv.min_clearance = checker->trajectoryClearance(rows.q);
      tv.limit_excess = checker->limitExcess(rows.q);
      if (tv.min_clearance < 0.0)
        tv.why = fmt::format("the path collides (clearance {:.4f} m)", tv.min_clearance);
      else if (tv.limit_excess > 0.0)
        tv.why = fmt::format("a joint leaves its limits by {:.3g} rad", tv.limit_excess);
      for (std::size_t s = 0; s < d.segments.size() && tv.why.empty(); ++s)
        if (d.segments[s].status != "direct" && d.segments[s].status != "planned")
          tv.why = fmt::format("segment {} ({} to {}) is {}: {}", s + 1, endName(d.segments[s].from),
                               endName(d.segments[s].to), d.segments[s].status,
                               d.segments[s].reason.empty() ? "no verified path there" : d.segments[s].reason);
      tv.tool_path_length = checker->toolPathLength(rows.q);
      std::vector<int> visited;
      for (const auto& t : d.targets) visited.push_back(t.target);
      std::sort(visited.begin(), visited.end());
      for (std::size_t i = 0; i + 1 < visited.size(); ++i)
        tv.target_tour_length += (task.targets[visited[i + 1]].position - task.targets[visited[i]].position).norm();
      if (!d.motion.file.empty()) {
        const fs::path mcsv = fs::path(folder) / d.motion.file;
        const auto m = results::parseTrajectoryCsv(task::readFolderFile(folder, d.motion.file, "motion", task::FileLimits::motion), mcsv.string(), checker->numJoints(), true);
        tv.has_motion = true;
        tv.duration_s = m.t.empty() ? 0.0 : m.t.back();
        tv.effort = checker->effort(m.t, m.q, m.qd, m.qdd);
        verify::MotionLimits limits{checker->speedLimits(), checker->accelerationLimits(), checker->lowerLimits(),
                                    checker->upperLimits(), checker->torqueLimits(), nullptr};
        const verify::DesignChecker& c = *checker;
        limits.torques = [&c](const Eigen::VectorXd& q, const Eigen::VectorXd& dq, const Eigen::VectorXd& ddq) {
          return c.torques(q, dq, ddq);
        };
        tv.motion = verify::checkMotion(m.t, m.q, m.qd, m.qdd, limits);
        if (m.q != rows.q || m.t != rows.t) {
          tv.motion.ok = false;
          tv.motion.why = mcsv.string() + " and " + csv.string() + " give different rows";
        }
        if (tv.why.empty() && !tv.motion.ok) tv.why = "the motion: " + tv.motion.why;
      }
      tv.ok = tv.why.empty();
      out.trajectories_ok = out.trajectories_ok && tv.ok;
    }
    out.designs.push_back(std::move(dv));
  }
  if (!out.designs.empty()) {
    const DesignVerdict& first = out.designs.front();
    std::vector<bool> listed(task.targets.size(), false);
    for (const auto& c : first.targets) listed[c.target] = c.reached;
    out.first_design_solves = std::all_of(listed.begin(), listed.end(), [](bool b) { return b; }) &&
                              first.has_trajectory && first.trajectory.ok;
  }
  return out;
}

}  // namespace modsynth::pipeline
