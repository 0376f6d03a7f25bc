#include <cmath>

#include <nlohmann/json.hpp>

#include "modsynth/io/result_files.hpp"

namespace modsynth::io {

using json = nlohmann::ordered_json;

namespace {
json number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }
}  // namespace

namespace {
json vec3(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }
json targetRef(int t) { return t >= 0 ? json(t) : json("via"); }
}  // namespace

std::string resultJson(const task::TaskSpec& task, const synth::SynthSummary& summary,
                       const std::vector<DesignReport>& reports, const RunInfo& run,
                       const plan::PipelineResult* pipeline) {
  json root;
  root["format"] = 1;
  root["task"] = task.name;
  root["status"] = synth::to_string(summary.status);
  root["time_s"] = std::round(summary.time_s * 1000.0) / 1000.0;
  json designs = json::array();
  for (const auto& rep : reports) {
    const synth::Design& d = *rep.design;
    const std::string k = std::to_string(rep.id);
    json jd;
    jd["id"] = rep.id;
    jd["dof"] = d.chain.numJoints();
    jd["modules"] = d.candidate.modules;
    json params = json::object();
    for (int i = 0; i < d.chain.numDesign(); ++i) params[d.chain.design[i].name] = d.d[i];
    jd["parameters"] = params;
    jd["urdf"] = "design_" + k + ".urdf";
    json names = json::array();
    for (const auto& j : d.chain.joints) names.push_back(j.name);
    jd["joint_names"] = names;
    jd["tip_link"] = "end_effector";
    json targets = json::array();
    for (std::size_t ci = 0; ci < rep.checks.size(); ++ci) {
      const auto& c = rep.checks[ci];
      const Eigen::VectorXd& q = rep.q[ci];
      json jt;
      jt["target"] = c.target;
      jt["q"] = std::vector<double>(q.data(), q.data() + q.size());
      jt["position_error"] = c.pose.position_error;
      jt["angle_error_deg"] = c.pose.angle_error_deg;
      jt["min_clearance"] = number(c.pose.min_clearance);
      jt["max_torque_ratio"] = c.pose.max_torque_ratio;
      targets.push_back(jt);
    }
    jd["targets"] = targets;
    jd["trajectory"] = "design_" + k + "_trajectory.csv";
    if (rep.trajectory) {
      json segs = json::array();
      for (std::size_t i = 0; i < rep.trajectory->segments.size(); ++i) {
        const auto& sp = rep.trajectory->segments[i];
        segs.push_back({{"from", targetRef(rep.segment_from[i])},
                        {"to", targetRef(rep.segment_to[i])},
                        {"status", plan::to_string(sp.status)},
                        {"states", sp.path.size()},
                        {"planning_time_s", std::round(sp.seconds * 1e4) / 1e4},
                        {"states_checked", sp.states_checked}});
      }
      jd["trajectory_rows"] = rep.trajectory->states.size();
      jd["trajectory_ok"] = rep.trajectory->ok();
      if (rep.trajectory_checked) jd["trajectory_min_clearance"] = number(rep.trajectory_clearance);
      jd["segments"] = segs;
    }
    jd["picture"] = "design_" + k + ".svg";
    if (!d.candidate.base_label.empty()) jd["base_placement"] = d.candidate.base_label;
    jd["nlp"] = {{"status", synth::to_string(d.nlp_status)},
                 {"ipopt_status", d.ipopt_status},
                 {"optimized", d.optimized}};
    designs.push_back(jd);
  }
  root["designs"] = designs;
  root["unreached_targets"] = summary.unreached;
  root["seeds"] = {{"started", summary.seeds_started}, {"converged", summary.seeds_converged}};
  root["candidates_tried"] = summary.candidates_tried;
  root["seeding_time_s"] = std::round(summary.seeding_s * 1000.0) / 1000.0;
  root["nlp_time_s"] = std::round(summary.nlp_s * 1000.0) / 1000.0;
  root["method"] = run.method;
  root["rng_seed"] = run.rng_seed;
  root["threads"] = run.threads;
  if (pipeline) {
    json via = json::array();
    for (std::size_t i = 0; i < pipeline->task.targets.size(); ++i)
      if (pipeline->original_target[i] < 0) via.push_back(vec3(pipeline->task.targets[i].position));
    root["via_points"] = via;
    json rounds = json::array();
    for (const auto& r : pipeline->rounds) {
      json added = json::array();
      for (const auto& p : r.added) added.push_back(vec3(p));
      json jr = {{"round", r.round}, {"failed_segments", r.failed_segments}, {"added_via_points", added}};
      if (!r.note.empty()) jr["note"] = r.note;
      rounds.push_back(jr);
    }
    root["refinement"] = rounds;
  }
  if (run.cancelled) root["cancelled"] = true;
  return root.dump(2) + "\n";
}

}  // namespace modsynth::io
