#include <cmath>

#include <nlohmann/json.hpp>

#include "modsynth/io/result_files.hpp"

namespace modsynth::io {

using json = nlohmann::ordered_json;

namespace {
json number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }
}  // namespace

std::string resultJson(const task::TaskSpec& task, const synth::SynthSummary& summary,
                       const std::vector<DesignReport>& reports, const RunInfo& run) {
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
    for (const auto& c : rep.checks) {
      const Eigen::VectorXd& q = d.waypoints[d.target_waypoint[c.target]];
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
  root["rng_seed"] = run.rng_seed;
  root["threads"] = run.threads;
  if (run.cancelled) root["cancelled"] = true;
  return root.dump(2) + "\n";
}

}  // namespace modsynth::io
