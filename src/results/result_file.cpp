#include "modsynth/results/result_file.hpp"

#include <cmath>

#include <nlohmann/json.hpp>

#include "modsynth/task/input_error.hpp"

namespace modsynth::results {

using json = nlohmann::ordered_json;

const char* to_string(Status status) {
  switch (status) {
    case Status::Solved: return "solved";
    case Status::Partial: return "partial";
    case Status::Infeasible: return "infeasible";
    case Status::Timeout: return "timeout";
    case Status::Exhausted: return "exhausted";
  }
  return "?";
}

std::optional<Status> statusFromString(const std::string& name) {
  for (const Status s : {Status::Solved, Status::Partial, Status::Infeasible, Status::Timeout, Status::Exhausted})
    if (name == to_string(s)) return s;
  return std::nullopt;
}

namespace {

json number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }
// Divided by the inverse (a whole number for units 10^-k) so that the result is the
// double nearest the decimal and prints as such (0.043, not 0.043000000000000003).
double rounded(double v, double unit) {
  const double per_unit = std::round(1.0 / unit);
  return std::round(v * per_unit) / per_unit;
}
json vec3(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }
json targetRef(int t) { return t >= 0 ? json(t) : json("via"); }

json designJson(const DesignResult& d) {
  json jd;
  jd["id"] = d.id;
  jd["dof"] = d.dof;
  jd["modules"] = d.modules;
  json params = json::object();
  for (const auto& [name, value] : d.parameters) params[name] = value;
  jd["parameters"] = params;
  jd["urdf"] = d.urdf;
  jd["joint_names"] = d.joint_names;
  jd["tip_link"] = d.tip_link;
  json targets = json::array();
  for (const auto& t : d.targets)
    targets.push_back({{"target", t.target},
                       {"q", t.q},
                       {"position_error", t.position_error},
                       {"angle_error_deg", t.angle_error_deg},
                       {"min_clearance", number(t.min_clearance)},
                       {"max_torque_ratio", t.max_torque_ratio},
                       {"tool_position", vec3(t.tool_position)},
                       {"tool_axis", vec3(t.tool_axis)}});
  jd["targets"] = targets;
  jd["trajectory"] = d.trajectory;
  jd["trajectory_rows"] = d.trajectory_rows;
  jd["trajectory_ok"] = d.trajectory_ok;
  jd["trajectory_reason"] = d.trajectory_reason.empty() ? json(nullptr) : json(d.trajectory_reason);
  jd["trajectory_min_clearance"] = number(d.trajectory_min_clearance);
  json segs = json::array();
  for (const auto& s : d.segments) {
    segs.push_back({{"from", targetRef(s.from)},
                    {"to", targetRef(s.to)},
                    {"status", s.status},
                    {"states", s.states},
                    {"planning_time_s", rounded(s.planning_time_s, 1e-4)},
                    {"states_checked", s.states_checked}});
    if (!s.reason.empty()) segs.back()["reason"] = s.reason;
  }
  jd["segments"] = segs;
  jd["motion"] = {{"file", d.motion.file},
                  {"duration_s", rounded(d.motion.duration_s, 1e-6)},
                  {"max_speed_ratio", rounded(d.motion.max_speed_ratio, 1e-6)},
                  {"max_acceleration_ratio", rounded(d.motion.max_acceleration_ratio, 1e-6)},
                  {"max_torque_ratio", rounded(d.motion.max_torque_ratio, 1e-6)},
                  {"max_torque_joint", d.motion.max_torque_joint},
                  {"max_torque_time_s", rounded(d.motion.max_torque_time_s, 1e-6)},
                  {"limits_ok", d.motion.limits_ok},
                  {"effort", d.motion.effort},
                  {"timing_time_s", rounded(d.motion.timing_s, 1e-6)}};
  jd["tool_path_length"] = rounded(d.tool_path_length, 1e-6);
  jd["target_tour_length"] = rounded(d.target_tour_length, 1e-6);
  // Undefined (null) without a tour: fewer than two targets reached, or all at one point.
  jd["path_length_ratio"] = d.target_tour_length > 1e-9 ? json(rounded(d.path_length_ratio, 1e-4)) : json(nullptr);
  if (!d.picture.empty()) jd["picture"] = d.picture;
  if (!d.view.empty()) jd["view"] = d.view;
  if (!d.hrdf.empty()) jd["hrdf"] = d.hrdf;
  if (!d.cobra_solution.empty()) jd["cobra_solution"] = d.cobra_solution;
  if (!d.parts_file.empty()) jd["parts_list"] = d.parts_file;
  json counts = json::object();
  for (const auto& [name, n] : d.parts.counts) counts[name] = n;
  json links = json::array();
  for (const auto& l : d.parts.links)
    links.push_back({{"module", l.module}, {"name", l.name}, {"extension_mm", rounded(l.extension_mm, 1e-3)},
                     {"twist_deg", rounded(l.twist_deg, 1e-3)}});
  jd["parts"] = {{"modules", counts}, {"links", links}, {"mass_kg", rounded(d.parts.mass_kg, 1e-6)}};
  if (!d.base_placement.empty()) jd["base_placement"] = d.base_placement;
  if (!d.waypoints.empty()) {
    jd["waypoints"] = d.waypoints;
    jd["target_waypoints"] = d.target_waypoints;
  }
  jd["objective"] = d.objective;
  if (!d.loads.empty()) {
    json loads = json::array();
    for (const auto& l : d.loads)
      loads.push_back({{"module", l.module}, {"name", l.name}, {"carried_kg", rounded(l.carried_kg, 1e-6)},
                       {"max_kg", l.max_kg}});
    jd["loads"] = loads;
  }
  jd["nlp"] = {{"status", d.nlp.status}, {"ipopt_status", d.nlp.ipopt_status}, {"optimized", d.nlp.optimized},
               {"path_holds", d.nlp.path_holds}};
  return jd;
}

}  // namespace

std::string resultJson(const Result& r) {
  json root;
  root["format"] = r.format;
  root["task"] = r.task;
  root["status"] = to_string(r.status);
  root["time_s"] = rounded(r.time_s, 1e-3);
  root["on_infeasible"] = r.on_infeasible;
  json designs = json::array();
  for (const auto& d : r.designs) designs.push_back(designJson(d));
  root["designs"] = designs;
  root["unreached_targets"] = r.unreached_targets;
  json unreached = json::array();
  for (const auto& u : r.unreached) {
    json ju = {{"target", u.target}, {"reason", u.reason}, {"proved", u.proved}, {"detail", u.detail}};
    if (!u.conflicts.empty()) ju["conflicts"] = u.conflicts;
    unreached.push_back(ju);
  }
  root["unreached"] = unreached;
  if (r.on_infeasible == "multi-design") root["cover_complete"] = r.cover_complete;
  root["seeds"] = {{"started", r.seeds_started}, {"converged", r.seeds_converged}};
  root["candidates_tried"] = r.candidates_tried;
  root["seeding_time_s"] = rounded(r.seeding_time_s, 1e-3);
  root["nlp_time_s"] = rounded(r.nlp_time_s, 1e-3);
  root["nlp_longest_time_s"] = rounded(r.nlp_longest_time_s, 1e-3);
  root["nlp_solves"] = {{"solves", r.nlp_solves}, {"iterations", r.nlp_iterations}};
  root["method"] = r.method;
  root["rng_seed"] = r.rng_seed;
  root["threads"] = r.threads;
  json via = json::array();
  for (const auto& p : r.via_points) via.push_back(vec3(p));
  root["via_points"] = via;
  json rounds = json::array();
  for (const auto& rr : r.refinement) {
    json added = json::array();
    for (const auto& p : rr.added_via_points) added.push_back(vec3(p));
    json jr = {{"round", rr.round}, {"failed_segments", rr.failed_segments}, {"added_via_points", added}};
    if (!rr.note.empty()) jr["note"] = rr.note;
    rounds.push_back(jr);
  }
  root["refinement"] = rounds;
  json searches = json::array();
  for (const auto& sr : r.searches) {
    json levels = json::array();
    for (const auto& l : sr.levels)
      levels.push_back({{"dof", l.dof},
                        {"candidates", l.candidates},
                        {"skipped", l.skipped},
                        {"starts", l.starts},
                        {"minima", l.minima},
                        {"seen_once", l.seen_once},
                        {"new_minimum_chance", rounded(l.new_minimum_chance, 1e-4)},
                        {"outcome", l.outcome},
                        {"unplannable", l.unplannable},
                        {"search", l.search},
                        {"screens", l.screens},
                        {"screened", l.screened}});
    json skipped = json::array();
    for (const auto& k : sr.skipped) {
      json jk = {{"modules", k.modules}, {"part", k.part}, {"obstacle", k.obstacle},
                 {"shortfall", rounded(k.shortfall, 1e-6)}};
      if (!k.base_placement.empty()) jk["base_placement"] = k.base_placement;
      skipped.push_back(jk);
    }
    searches.push_back({{"targets", sr.targets}, {"outcome", sr.outcome}, {"levels", levels}, {"skipped", skipped}});
  }
  root["searches"] = searches;
  if (!r.elimination.empty()) {
    json stages = json::array();
    for (const auto& e : r.elimination)
      stages.push_back({{"joints_before", e.joints_before},
                        {"joints_after", e.joints_after},
                        {"merged", e.merged},
                        {"modules_before", e.modules_before},
                        {"modules_after", e.modules_after},
                        {"residual_at_merge", e.residual_at_merge},
                        {"residual_after_elimination", e.residual_after_elimination},
                        {"residual_after_reoptimization", e.residual_after_reoptimization},
                        {"from_seed", e.from_seed},
                        {"verified", e.verified},
                        {"elimination_time_s", rounded(e.elimination_time_s, 1e-4)},
                        {"reoptimization_time_s", rounded(e.reoptimization_time_s, 1e-4)}});
    root["elimination"] = stages;
  }
  if (r.warm_start)
    root["warm_start"] = {{"from", r.warm_start->from}, {"used", r.warm_start->used}, {"detail", r.warm_start->detail}};
  root["time_limited"] = r.time_limited;
  root["cancelled"] = r.cancelled;
  // Invalid UTF-8 (a path from the command line) becomes U+FFFD rather than an exception.
  return root.dump(2, ' ', false, json::error_handler_t::replace) + "\n";
}

namespace {

double numberOrInf(const json& v) { return v.is_null() ? std::numeric_limits<double>::infinity() : v.get<double>(); }
int targetIndex(const json& v) { return v.is_string() && v.get<std::string>() == "via" ? -1 : v.get<int>(); }
Eigen::Vector3d point(const json& v) {
  const auto p = v.get<std::vector<double>>();
  if (p.size() != 3) throw std::invalid_argument("expected 3 numbers");
  return {p[0], p[1], p[2]};
}
template <class T>
T valueOr(const json& j, const char* key, T fallback) {
  return j.contains(key) ? j.at(key).get<T>() : fallback;
}

DesignResult parseDesign(const json& jd) {
  DesignResult d;
  d.id = jd.at("id").get<int>();
  d.dof = jd.at("dof").get<int>();
  d.modules = jd.at("modules").get<std::vector<std::string>>();
  for (const auto& [name, value] : jd.at("parameters").items()) d.parameters.emplace_back(name, value.get<double>());
  d.urdf = jd.at("urdf").get<std::string>();
  d.joint_names = jd.at("joint_names").get<std::vector<std::string>>();
  d.tip_link = jd.at("tip_link").get<std::string>();
  for (const auto& jt : jd.at("targets")) {
    TargetResult t;
    t.target = jt.at("target").get<int>();
    t.q = jt.at("q").get<std::vector<double>>();
    t.position_error = valueOr(jt, "position_error", 0.0);
    t.angle_error_deg = valueOr(jt, "angle_error_deg", 0.0);
    t.min_clearance = jt.contains("min_clearance") ? numberOrInf(jt.at("min_clearance")) : t.min_clearance;
    t.max_torque_ratio = valueOr(jt, "max_torque_ratio", 0.0);
    if (jt.contains("tool_position")) t.tool_position = point(jt.at("tool_position"));
    if (jt.contains("tool_axis")) t.tool_axis = point(jt.at("tool_axis"));
    d.targets.push_back(std::move(t));
  }
  d.trajectory = valueOr<std::string>(jd, "trajectory", "");
  d.trajectory_rows = valueOr(jd, "trajectory_rows", 0);
  d.trajectory_ok = valueOr(jd, "trajectory_ok", false);
  if (jd.contains("trajectory_reason") && jd.at("trajectory_reason").is_string())
    d.trajectory_reason = jd.at("trajectory_reason").get<std::string>();
  if (jd.contains("trajectory_min_clearance")) d.trajectory_min_clearance = numberOrInf(jd.at("trajectory_min_clearance"));
  if (jd.contains("segments"))
    for (const auto& js : jd.at("segments")) {
      SegmentResult s;
      s.from = targetIndex(js.at("from"));
      s.to = targetIndex(js.at("to"));
      s.status = js.at("status").get<std::string>();
      s.states = valueOr(js, "states", 0);
      s.planning_time_s = valueOr(js, "planning_time_s", 0.0);
      s.states_checked = valueOr(js, "states_checked", 0L);
      s.reason = valueOr<std::string>(js, "reason", "");
      d.segments.push_back(std::move(s));
    }
  if (jd.contains("motion")) {
    const auto& jm = jd.at("motion");
    d.motion.file = valueOr<std::string>(jm, "file", "");
    d.motion.duration_s = valueOr(jm, "duration_s", 0.0);
    d.motion.max_speed_ratio = valueOr(jm, "max_speed_ratio", 0.0);
    d.motion.max_acceleration_ratio = valueOr(jm, "max_acceleration_ratio", 0.0);
    d.motion.max_torque_ratio = valueOr(jm, "max_torque_ratio", 0.0);
    d.motion.max_torque_joint = valueOr(jm, "max_torque_joint", 0);
    d.motion.max_torque_time_s = valueOr(jm, "max_torque_time_s", 0.0);
    d.motion.limits_ok = valueOr(jm, "limits_ok", false);
    d.motion.effort = valueOr(jm, "effort", 0.0);
    d.motion.timing_s = valueOr(jm, "timing_time_s", 0.0);
  }
  d.tool_path_length = valueOr(jd, "tool_path_length", 0.0);
  d.objective = valueOr(jd, "objective", 0.0);
  d.target_tour_length = valueOr(jd, "target_tour_length", 0.0);
  if (jd.contains("path_length_ratio") && !jd.at("path_length_ratio").is_null())
    d.path_length_ratio = jd.at("path_length_ratio").get<double>();
  d.picture = valueOr<std::string>(jd, "picture", "");
  d.view = valueOr<std::string>(jd, "view", "");
  if (jd.contains("waypoints")) {
    d.waypoints = jd.at("waypoints").get<std::vector<std::vector<double>>>();
    d.target_waypoints = jd.at("target_waypoints").get<std::vector<int>>();
  }
  d.hrdf = valueOr<std::string>(jd, "hrdf", "");
  d.cobra_solution = valueOr<std::string>(jd, "cobra_solution", "");
  d.parts_file = valueOr<std::string>(jd, "parts_list", "");
  if (jd.contains("parts")) {
    const auto& jp = jd.at("parts");
    if (jp.contains("modules"))
      for (const auto& [name, n] : jp.at("modules").items()) d.parts.counts[name] = n.get<int>();
    if (jp.contains("links"))
      for (const auto& jl : jp.at("links"))
        d.parts.links.push_back({jl.at("module").get<int>(), jl.at("name").get<std::string>(),
                                 jl.at("extension_mm").get<double>(), jl.at("twist_deg").get<double>()});
    d.parts.mass_kg = valueOr(jp, "mass_kg", 0.0);
  }
  d.base_placement = valueOr<std::string>(jd, "base_placement", "");
  if (jd.contains("loads"))
    for (const auto& jl : jd.at("loads"))
      d.loads.push_back({jl.at("module").get<int>(), jl.at("name").get<std::string>(),
                         jl.at("carried_kg").get<double>(), jl.at("max_kg").get<double>()});
  if (jd.contains("nlp")) {
    const auto& n = jd.at("nlp");
    d.nlp.status = valueOr<std::string>(n, "status", "failed");
    d.nlp.ipopt_status = valueOr(n, "ipopt_status", 0);
    d.nlp.optimized = valueOr(n, "optimized", false);
    d.nlp.path_holds = valueOr(n, "path_holds", true);
  }
  return d;
}

}  // namespace

Result parseResultJson(const std::string& text, const std::string& file) {
  json root;
  try {
    root = json::parse(text);
  } catch (const json::parse_error& e) {
    // Not e.what(): it quotes the text read, and the file may be any file.
    throw task::InputError(file + ": not valid JSON (at byte " + std::to_string(e.byte) + ")");
  } catch (const json::exception& e) {
    throw task::InputError(file + ": not valid JSON");
  }
  Result r;
  try {
    if (!root.is_object()) throw std::invalid_argument("expected a JSON object");
    r.format = root.at("format").get<int>();
    if (r.format != 1) throw std::invalid_argument("format " + std::to_string(r.format) + ", expected 1");
    r.task = root.at("task").get<std::string>();
    const auto status = statusFromString(root.at("status").get<std::string>());
    if (!status) throw std::invalid_argument("status: expected solved, partial, infeasible or timeout");
    r.status = *status;
    r.time_s = valueOr(root, "time_s", 0.0);
    for (const auto& jd : root.at("designs")) r.designs.push_back(parseDesign(jd));
    r.on_infeasible = valueOr<std::string>(root, "on_infeasible", "report");
    r.unreached_targets = valueOr(root, "unreached_targets", std::vector<int>{});
    if (root.contains("unreached"))
      for (const auto& ju : root.at("unreached")) {
        UnreachedResult u;
        u.target = ju.at("target").get<int>();
        u.reason = ju.at("reason").get<std::string>();
        u.proved = valueOr(ju, "proved", false);
        u.detail = valueOr<std::string>(ju, "detail", "");
        u.conflicts = valueOr(ju, "conflicts", std::vector<int>{});
        r.unreached.push_back(std::move(u));
      }
    r.cover_complete = valueOr(root, "cover_complete", false);
    if (root.contains("seeds")) {
      r.seeds_started = valueOr(root.at("seeds"), "started", 0);
      r.seeds_converged = valueOr(root.at("seeds"), "converged", 0);
    }
    r.candidates_tried = valueOr(root, "candidates_tried", 0);
    r.seeding_time_s = valueOr(root, "seeding_time_s", 0.0);
    r.nlp_time_s = valueOr(root, "nlp_time_s", 0.0);
    r.nlp_longest_time_s = valueOr(root, "nlp_longest_time_s", 0.0);
    if (root.contains("nlp_solves") && root["nlp_solves"].is_object()) {
      r.nlp_solves = valueOr(root["nlp_solves"], "solves", 0);
      r.nlp_iterations = valueOr(root["nlp_solves"], "iterations", 0);
    }
    r.method = valueOr<std::string>(root, "method", "nlp");
    r.rng_seed = valueOr<std::uint64_t>(root, "rng_seed", 1);
    r.threads = valueOr(root, "threads", 1);
    if (root.contains("via_points"))
      for (const auto& p : root.at("via_points")) r.via_points.push_back(point(p));
    if (root.contains("refinement"))
      for (const auto& jr : root.at("refinement")) {
        RefinementResult rr;
        rr.round = jr.at("round").get<int>();
        rr.failed_segments = valueOr(jr, "failed_segments", 0);
        if (jr.contains("added_via_points"))
          for (const auto& p : jr.at("added_via_points")) rr.added_via_points.push_back(point(p));
        rr.note = valueOr<std::string>(jr, "note", "");
        r.refinement.push_back(std::move(rr));
      }
    if (root.contains("searches"))
      for (const auto& js : root.at("searches")) {
        SearchResult sr;
        sr.targets = valueOr(js, "targets", std::vector<int>{});
        sr.outcome = valueOr<std::string>(js, "outcome", "");
        if (js.contains("levels"))
          for (const auto& jl : js.at("levels"))
            sr.levels.push_back({valueOr(jl, "dof", 0), valueOr(jl, "candidates", 0), valueOr(jl, "skipped", 0),
                                 valueOr(jl, "starts", 0), valueOr(jl, "minima", 0), valueOr(jl, "seen_once", 0),
                                 valueOr(jl, "new_minimum_chance", 1.0), valueOr<std::string>(jl, "outcome", ""),
                                 valueOr(jl, "unplannable", 0), valueOr<std::string>(jl, "search", "race"),
                                 valueOr(jl, "screens", 0), valueOr(jl, "screened", 0)});
        if (js.contains("skipped"))
          for (const auto& jk : js.at("skipped"))
            sr.skipped.push_back({valueOr(jk, "modules", std::vector<std::string>{}),
                                  valueOr<std::string>(jk, "base_placement", ""), valueOr<std::string>(jk, "part", ""),
                                  valueOr(jk, "obstacle", 0), valueOr(jk, "shortfall", 0.0)});
        r.searches.push_back(std::move(sr));
      }
    r.time_limited = valueOr(root, "time_limited", false);
    r.cancelled = valueOr(root, "cancelled", false);
  } catch (const json::exception& e) {
    throw task::InputError(file + ": missing or malformed field: " + e.what());
  } catch (const std::invalid_argument& e) {
    throw task::InputError(file + ": " + e.what());
  }
  return r;
}

}  // namespace modsynth::results
