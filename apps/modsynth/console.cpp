#include "console.hpp"

#include <unistd.h>

#include <cmath>

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace modsynth::cli {

ProgressLine::ProgressLine(bool quiet) : quiet_(quiet), tty_(isatty(STDERR_FILENO) != 0) {}

void ProgressLine::operator()(const run::Progress& p) {
  if (quiet_) return;
  if (!tty_ && p.elapsed - last_ < 1.0) return;  // plain lines at most once a second
  // A terminal's line at most 20 times a second within one stage (Ipopt reports every
  // iteration).
  if (tty_ && p.elapsed - last_ < 0.05 && p.stage == last_stage_) return;
  last_ = p.elapsed;
  last_stage_ = p.stage;
  // Once a design reaches every target the residual is 0; a ranking that runs on says
  // how many it has.
  const std::string found = p.designs > 0     ? fmt::format("designs found {}", p.designs)
                            : p.best_cost <= 0.0 ? std::string("a start reaches every target")  // its design not yet taken
                                                 : fmt::format("best residual {:.3g}", p.best_cost);
  const std::string line =
      p.candidates > 0
          ? fmt::format("dof {} | candidate {}/{} | seeds {} | {} | {} | {:.1f} s", p.dof, p.candidate, p.candidates,
                        p.seeds_started, found, p.stage, p.elapsed)
      : p.candidates < 0  // the genetic search draws its candidates as it goes
          ? fmt::format("dof {} | candidate {} (genetic search) | seeds {} | {} | {} | {:.1f} s", p.dof,
                        p.candidate, p.seeds_started, found, p.stage, p.elapsed)
          : fmt::format("{} | {:.1f} s", p.stage, p.elapsed);
  if (tty_) fmt::print(stderr, "\r\033[K{}", line);
  else fmt::print(stderr, "{}\n", line);
  shown_ = true;
}

void ProgressLine::done() {
  if (tty_ && shown_) fmt::print(stderr, "\n");
}

namespace {

// The per-target table of synth and verify: a header and the five measured columns.
std::string targetHeader() {
  return fmt::format("  {:>6} {:>12} {:>10} {:>12} {:>8}", "target", "pos err (m)", "angle (°)", "clearance", "torque");
}
std::string targetColumns(int target, double position_error, double angle_deg, double clearance, double torque) {
  return fmt::format("  {:>6} {:>12.2e} {:>10.3f} {:>12} {:>8.2f}", target, position_error, angle_deg,
                     std::isfinite(clearance) ? fmt::format("{:.4f}", clearance) : "-", torque);
}

}  // namespace

std::string resultSummary(const results::Result& r, const std::string& result_path) {
  std::string out = fmt::format("task      {}\nstatus    {}{}\ntime      {:.2f} s ({} starts, {} reached every target, {} candidates)\n",
                                r.task, results::to_string(r.status),
                                r.cancelled ? " (cancelled)" : (r.time_limited ? " (time limit reached)" : ""),
                                r.time_s, r.seeds_started, r.seeds_converged, r.candidates_tried);
  // Alternatives (solver.keep) say what ranks them; a multi-design cover does not rank.
  const bool ranked = r.designs.size() > 1 && r.on_infeasible != "multi-design";
  for (const auto& d : r.designs) {
    out += fmt::format("design {}  {} joints: {}{}{}\n", d.id, d.dof, fmt::join(d.modules, " "),
                       d.base_placement.empty() ? "" : " (" + d.base_placement + ")",
                       ranked ? fmt::format(", objective {:.4g}, effort {:.3g}", d.objective, d.motion.effort) : "");
    out += targetHeader() + "\n";
    for (const auto& t : d.targets)
      out += targetColumns(t.target, t.position_error, t.angle_error_deg, t.min_clearance, t.max_torque_ratio) + "\n";
    int direct = 0, planned = 0, failed = 0;
    double plan_s = 0.0;
    for (const auto& s : d.segments) {
      direct += s.status == "direct";
      planned += s.status == "planned";
      failed += s.status != "direct" && s.status != "planned";
      plan_s += s.planning_time_s;
    }
    // No segments: the path through the design's waypoints was written as it is
    // (`--planner none`, or a partial design of a stopped run), or there is no motion.
    const std::string how = d.trajectory_rows <= 1 ? "one pose, no motion"
                            : d.segments.empty()   ? "through the design's waypoints, not planned"
                                                   : fmt::format("{} segments direct, {} planned, {} failed ({:.2f} s)",
                                                                 direct, planned, failed, plan_s);
    out += fmt::format("  trajectory: {} rows, {}; clearance {}{}\n", d.trajectory_rows, how,
                       std::isfinite(d.trajectory_min_clearance) ? fmt::format("{:.4f} m", d.trajectory_min_clearance)
                                                                 : "-",
                       d.trajectory_ok ? "" : "  NOT VERIFIED: " + d.trajectory_reason);
  }
  if (!r.via_points.empty()) out += fmt::format("via points added: {}\n", r.via_points.size());
  if (!r.unreached.empty()) {
    out += "unreached targets:\n";
    for (const auto& u : r.unreached)
      out += fmt::format("  {:>6}  {} ({}): {}\n", u.target, u.reason, u.proved ? "proved" : "search", u.detail);
  }
  if (r.on_infeasible == "multi-design" && r.designs.size() > 1)
    out += fmt::format("cover     {} designs{}\n", r.designs.size(),
                       r.cover_complete ? " reach every target together" : ", not every target");
  if (r.warm_start) out += fmt::format("warm      {}\n", r.warm_start->detail);
  for (const auto& e : r.elimination)
    out += fmt::format("eliminate joints {} and {}: {} -> {} joints, residual {:.2g} after elimination, {}\n", e.merged[0],
                       e.merged[1], e.joints_before, e.joints_after, e.residual_after_elimination,
                       e.verified ? fmt::format("re-solved and verified ({:.2f} s)", e.reoptimization_time_s)
                                  : "the merged arm does not solve");
  out += fmt::format("written   {}\n", result_path);
  return out;
}

std::string skippedCandidates(const results::Result& r) {
  std::string out;
  for (const auto& search : r.searches)
    for (const auto& k : search.skipped)
      out += fmt::format("skipped {}{}: {} is {:.4f} m too close to obstacle {}\n", fmt::join(k.modules, " "),
                         k.base_placement.empty() ? "" : " (" + k.base_placement + ")", k.part, k.shortfall,
                         k.obstacle);
  return out;
}

std::string verdictTables(const pipeline::FolderVerdict& v, int targets) {
  std::string out;
  for (const auto& d : v.designs) {
    out += fmt::format("design {} ({})\n", d.id, d.urdf);
    for (const auto& l : d.loads)
      out += fmt::format("  module {} carries {:.4f} kg of its {:g} kg: {}\n", l.module + 1, l.carried, l.max_mass,
                         l.ok() ? "ok" : "OVER ITS LIMIT");
    const bool loads_ok = verify::loadsHold(d.loads);
    out += targetHeader() + "  verdict\n";
    for (const auto& c : d.targets) {
      std::string verdict = c.reached ? "ok" : "FAILED";
      if (!c.reached && c.pose.joint_limit_excess > 0.0)
        verdict += fmt::format(": a joint {:.3g} rad outside its limits", c.pose.joint_limit_excess);
      else if (!c.reached && !loads_ok)
        verdict += ": a module carries more than its limit";
      out += targetColumns(c.target, c.pose.position_error, c.pose.angle_error_deg, c.pose.min_clearance,
                           c.pose.max_torque_ratio) +
             "  " + verdict + "\n";
    }
    if (d.has_trajectory) {
      const auto& tr = d.trajectory;
      std::string verdict = "ok";
      if (tr.min_clearance < 0.0) verdict = "COLLIDES";
      else if (tr.limit_excess > 0.0) verdict = fmt::format("A JOINT LEAVES ITS LIMITS by {:.3g} rad", tr.limit_excess);
      else if (!tr.ok) verdict = "NOT VERIFIED: " + tr.why;
      const std::string clearance =
          std::isfinite(tr.min_clearance) ? fmt::format("{:.4f} m", tr.min_clearance) : "- (no obstacles)";
      out += fmt::format("  trajectory {}: {} rows, min clearance {} along the whole path: {}\n", tr.file, tr.rows,
                         clearance, verdict);
    }
  }
  out += fmt::format("{}: {} of {} targets reached and verified{}\n", v.first_design_solves ? "solved" : "not solved",
                     v.reachedCount(), targets,
                     v.first_design_solves ? ", design 1 along a verified trajectory"
                                           : (v.allOk() ? " (no one design reaches them all)" : ""));
  return out;
}

}  // namespace modsynth::cli
