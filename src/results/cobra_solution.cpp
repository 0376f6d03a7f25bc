#include "modsynth/results/cobra_solution.hpp"

#include <cmath>
#include <ctime>
#include <fstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace modsynth::results {

using nlohmann::json;

TrajectoryRows sampleAtStep(const TrajectoryRows& rows, const std::vector<int>& stops, double step,
                            std::vector<int>* stop_samples) {
  if (rows.q.empty() || rows.qd.size() != rows.q.size() || rows.qdd.size() != rows.q.size())
    throw std::invalid_argument("sampleAtStep: a motion with velocities and accelerations");
  if (!(step > 0.0)) throw std::invalid_argument("sampleAtStep: step > 0");
  std::vector<int> at = stops;
  if (at.empty() || at.front() != 0) at.insert(at.begin(), 0);
  const int last = static_cast<int>(rows.q.size()) - 1;
  if (at.back() != last) at.push_back(last);
  for (std::size_t s = 1; s < at.size(); ++s)
    if (at[s] < at[s - 1] || at[s] > last) throw std::invalid_argument("sampleAtStep: stops out of order");
  TrajectoryRows out;
  auto add = [&](const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd) {
    out.t.push_back(static_cast<double>(out.q.size()) * step);
    out.q.push_back(q);
    out.qd.push_back(qd);
    out.qdd.push_back(qdd);
  };
  std::vector<int> sample_of(rows.q.size(), -1);
  for (std::size_t s = 0; s + 1 < at.size(); ++s) {
    const int a = at[s], b = at[s + 1];
    sample_of[a] = static_cast<int>(out.q.size());
    const double duration = rows.t[b] - rows.t[a];
    if (!(duration > 0.0)) continue;  // two stops on one row
    const int n = std::max(1, static_cast<int>(std::ceil(duration / step - 1e-9)));
    const double k = n * step / duration;  // >= 1 but for rounding
    int i = a;
    for (int j = 0; j < n; ++j) {
      const double t = rows.t[a] + j * step / k;
      while (i + 1 < b && rows.t[i + 1] <= t) ++i;
      const double h = t - rows.t[i];
      add(rows.q[i] + h * rows.qd[i] + 0.5 * h * h * rows.qdd[i], (rows.qd[i] + h * rows.qdd[i]) / k,
          rows.qdd[i] / (k * k));
    }
  }
  sample_of[last] = static_cast<int>(out.q.size());
  add(rows.q[last], rows.qd[last], Eigen::VectorXd::Zero(rows.q[last].size()));
  if (stop_samples) {
    stop_samples->clear();
    for (int r : stops) stop_samples->push_back(sample_of[r]);
  }
  return out;
}

namespace {

json matrix(const Eigen::Matrix4d& m) {
  json out = json::array();
  for (int r = 0; r < 4; ++r) out.push_back({m(r, 0), m(r, 1), m(r, 2), m(r, 3)});
  return out;
}

json rowsOf(const std::vector<Eigen::VectorXd>& v) {
  json out = json::array();
  for (const auto& x : v) out.push_back(std::vector<double>(x.data(), x.data() + x.size()));
  return out;
}

std::string processorName() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) return line.substr(line.find_first_not_of(' ', colon + 1));
    }
  return "unknown";
}

std::string today() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char buf[16];
  std::strftime(buf, sizeof buf, "%Y-%m-%d", &utc);
  return buf;
}

// The samples with every pause held where it belongs; each goal's time into goal2time.
TrajectoryRows withPauses(const CobraSolutionInput& in, const TrajectoryRows& s, const std::vector<int>& samples,
                          json& goal2time) {
  const double step = in.task->time_step;
  // Per sample, the goals on it and the pauses after it: a pause after target k follows
  // the last goal reached at or before k; one before every goal reached holds the start.
  std::vector<std::vector<std::size_t>> goals_at(s.q.size());
  for (std::size_t g = 0; g < samples.size(); ++g) goals_at[samples[g]].push_back(g);
  std::vector<std::vector<const task::CobraTask::Pause*>> pauses_after(s.q.size());
  std::vector<const task::CobraTask::Pause*> leading;
  for (const auto& p : in.task->pauses) {
    int at = -1;
    for (std::size_t g = 0; g < samples.size(); ++g)
      if (in.goal_targets[g] <= p.after) at = samples[g];
    (at < 0 ? leading : pauses_after[at]).push_back(&p);
  }
  auto steps = [&](const task::CobraTask::Pause* p) { return static_cast<int>(std::ceil(p->duration / step - 1e-9)); };

  TrajectoryRows out;
  auto add = [&](const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd) {
    out.t.push_back(static_cast<double>(out.q.size()) * step);
    out.q.push_back(q), out.qd.push_back(qd), out.qdd.push_back(qdd);
  };
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(s.q.front().size());
  for (const auto* p : leading) {
    for (int h = 0; h <= steps(p); ++h) add(s.q.front(), zero, zero);
    goal2time[p->id] = out.t.back();
  }
  for (std::size_t i = 0; i < s.q.size(); ++i) {
    for (const std::size_t g : goals_at[i])
      goal2time[in.task->goal_ids.at(in.goal_targets[g])] = static_cast<double>(out.q.size()) * step;
    if (pauses_after[i].empty()) {
      // A goal's sample is at rest, accelerations too: a returnTo goal compares the
      // whole state (q, dq, ddq) with its goal's.
      if (goals_at[i].empty()) add(s.q[i], s.qd[i], s.qdd[i]);
      else add(s.q[i], zero, zero);
      continue;
    }
    add(s.q[i], zero, zero);  // the goal's sample, at rest
    for (const auto* p : pauses_after[i]) {
      for (int h = 0; h < steps(p); ++h) add(s.q[i], zero, zero);
      goal2time[p->id] = out.t.back();
    }
    if (i + 1 < s.q.size()) add(s.q[i], zero, s.qdd[i]);  // and on from here
  }
  return out;
}

}  // namespace

std::string cobraSolutionJson(const CobraSolutionInput& in) {
  if (!in.task || !in.rows) throw std::invalid_argument("cobraSolutionJson: a task and a motion");
  if (in.goal_targets.size() != in.goal_rows.size())
    throw std::invalid_argument("cobraSolutionJson: one row per goal reached");
  std::vector<int> samples;
  const TrajectoryRows sampled = sampleAtStep(*in.rows, in.goal_rows, in.task->time_step, &samples);
  json goal2time = json::object();
  const TrajectoryRows s = withPauses(in, sampled, samples, goal2time);
  json order = json::array(), connection = json::array();
  // A module set's connectors by their IDs, as Timor assembles them.
  auto spec = [&](std::size_t m) -> const model::ModuleSpec* {
    const model::ModuleSpec* found = in.catalog ? in.catalog->find(in.modules[m]) : nullptr;
    return found && found->type == model::ModuleType::Composed ? found : nullptr;
  };
  for (std::size_t m = 0; m < in.modules.size(); ++m) {
    order.push_back(in.modules[m]);
    if (m == 0) continue;
    const auto *a = spec(m - 1), *b = spec(m);
    connection.push_back({static_cast<int>(m) - 1, a ? a->connector_out.id : "output", static_cast<int>(m),
                          b ? b->connector_in.id : "input"});
  }
  const std::string base_connector = !in.modules.empty() && spec(0) ? spec(0)->connector_in.id : "input";
  const json out = {
      {"taskID", in.task->id},
      {"version", in.task->version},
      {"author", {"modsynth"}},
      {"email", json::array()},
      {"affiliation", json::array()},
      {"date", today()},
      {"computationTime", in.computation_time},
      {"processorName", processorName()},
      {"moduleSet", in.task->module_set},
      {"moduleOrder", order},
      {"moduleConnection", connection},
      {"baseConnection", json::array({json::array({0, base_connector, 0})})},
      {"basePose", json::array({matrix(in.base_pose.matrix())})},
      {"costFunction", "cyc"},
      {"cost", s.t.back()},
      {"trajectory", {{"t", s.t}, {"q", rowsOf(s.q)}, {"dq", rowsOf(s.qd)}, {"ddq", rowsOf(s.qdd)}, {"goal2time", goal2time}}},
  };
  return out.dump() + "\n";
}

}  // namespace modsynth::results
