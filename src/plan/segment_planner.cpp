#include "modsynth/plan/segment_planner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <mutex>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "modsynth/model/joint_range.hpp"

namespace modsynth::plan {

namespace ob = ompl::base;
namespace og = ompl::geometric;

bool PlanOptions::IsValid(std::string* why) const {
  if (planner == task::PlannerKind::None) return *why = "planner must be rrtconnect or rrtstar", false;
  if (iterations_per_segment < 1) return *why = "iterations per segment must be >= 1", false;
  if (!(time_per_segment > 0.0)) return *why = "time per segment must be > 0", false;
  if (simplify_steps < 0) return *why = "simplify steps must be >= 0", false;
  if (!(range > 0.0)) return *why = "range must be > 0", false;
  return true;
}

PlanOptions planOptionsFromTask(const task::TaskSpec& task) {
  PlanOptions o;
  if (task.planning.planner != task::PlannerKind::None) o.planner = task.planning.planner;
  o.iterations_per_segment = task.planning.iterations_per_segment;
  o.time_per_segment = task.planning.time_per_segment;
  return o;
}

const char* to_string(SegmentStatus status) {
  switch (status) {
    case SegmentStatus::Direct: return "direct";
    case SegmentStatus::Planned: return "planned";
    case SegmentStatus::Failed: return "failed";
    case SegmentStatus::InvalidStart: return "invalid-start";
    case SegmentStatus::InvalidGoal: return "invalid-goal";
  }
  return "?";
}

namespace {

// OMPL seeds every RNG it makes from one process-wide sequence. Each segment seeds its
// own streams (sampler, simplifier, RRT*) below; the sequence is fixed here once too, so
// whatever else draws from it (GNAT's pivots, which change speed, not answers) repeats.
void initOmpl() {
  static std::once_flag once;
  std::call_once(once, [] {
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    ompl::RNG::setSeed(1);
  });
}

std::uint_fast32_t localSeed(std::uint64_t seed, std::uint64_t stream) {
  return static_cast<std::uint_fast32_t>((seed ^ (stream * 0x9E3779B97F4A7C15ull)) % 4294967291u + 1u);
}

class SeededSampler : public ob::RealVectorStateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, std::uint_fast32_t seed) : ob::RealVectorStateSampler(space) {
    rng_.setLocalSeed(seed);
  }
};

class SeededSimplifier : public og::PathSimplifier {
 public:
  SeededSimplifier(const ob::SpaceInformationPtr& si, std::uint_fast32_t seed) : og::PathSimplifier(si) {
    rng_.setLocalSeed(seed);
  }
};

class SeededRrtStar : public og::RRTstar {
 public:
  SeededRrtStar(const ob::SpaceInformationPtr& si, std::uint_fast32_t seed) : og::RRTstar(si) { rng_.setLocalSeed(seed); }
};

Eigen::VectorXd toEigen(const ob::State* s, int n) {
  const auto* v = s->as<ob::RealVectorStateSpace::StateType>();
  Eigen::VectorXd q(n);
  for (int i = 0; i < n; ++i) q[i] = v->values[i];
  return q;
}

class ConservativeMotionValidator : public ob::MotionValidator {
 public:
  ConservativeMotionValidator(const ob::SpaceInformationPtr& si, const MotionChecker& checker, long* counter)
      : ob::MotionValidator(si), checker_(checker), counter_(counter) {}
  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    MotionStats st;
    const int n = checker_.numJoints();
    const bool ok = checker_.motionValid(toEigen(s1, n), toEigen(s2, n), &st);
    *counter_ += st.states_checked;
    ok ? ++valid_ : ++invalid_;
    return ok;
  }
  bool checkMotion(const ob::State* s1, const ob::State* s2, std::pair<ob::State*, double>& last) const override {
    // Bisect for the last valid state (used by RRT*'s and the simplifier's queries).
    if (checkMotion(s1, s2)) return true;
    const int n = checker_.numJoints();
    const Eigen::VectorXd a = toEigen(s1, n), b = toEigen(s2, n);
    double lo = 0.0, hi = 1.0;
    for (int i = 0; i < 20; ++i) {
      const double mid = 0.5 * (lo + hi);
      (checker_.motionValid(a, a + mid * (b - a)) ? lo : hi) = mid;
    }
    if (last.first) si_->getStateSpace()->interpolate(s1, s2, lo, last.first);
    last.second = lo;
    return false;
  }

 private:
  const MotionChecker& checker_;
  long* counter_;
};

// qb with each joint moved by -2 pi, 0 or +2 pi, within the joint's range; the nearest
// two choices per joint (64 wraps for 6 joints), qb itself first.
std::vector<Eigen::VectorXd> goalWraps(const Eigen::VectorXd& qb, const std::vector<model::Range>& ranges) {
  std::vector<Eigen::VectorXd> out{qb};
  for (int j = 0; j < qb.size(); ++j) {
    const double alt = qb[j] > 0.0 ? qb[j] - 2.0 * M_PI : qb[j] + 2.0 * M_PI;
    if (!ranges[j].contains(alt)) continue;
    const std::size_t count = out.size();
    for (std::size_t i = 0; i < count; ++i) {
      Eigen::VectorXd w = out[i];
      w[j] = alt;
      out.push_back(w);
    }
  }
  return out;
}

// The final check of a path: the fast rows first (a path that fails, fails cheaply),
// then FCL as well as the rows on a path that passed.
bool chainValid(const MotionChecker& c, const std::vector<Eigen::VectorXd>& path, long* counter) {
  for (const bool with_fcl : {false, true})
    for (std::size_t i = 0; i + 1 < path.size(); ++i) {
      MotionStats st;
      const bool ok = c.motionValid(path[i], path[i + 1], &st, with_fcl);
      *counter += st.states_checked;
      if (!ok) return false;
    }
  return true;
}

}  // namespace

SegmentPlan planSegment(const MotionChecker& checker, const Eigen::VectorXd& qa, const Eigen::VectorXd& qb,
                        const std::vector<Eigen::VectorXd>& via, const PlanOptions& options,
                        const run::Termination& termination, std::uint64_t seed) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("PlanOptions: " + why);
  initOmpl();
  const auto t0 = std::chrono::steady_clock::now();
  auto seconds = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  SegmentPlan out;
  if (!checker.valid(qa, true)) return out.status = SegmentStatus::InvalidStart, out.seconds = seconds(), out;
  if (!checker.valid(qb, true)) return out.status = SegmentStatus::InvalidGoal, out.seconds = seconds(), out;

  // A straight motion to each wrap of the goal first, nearest first: the fewest corners,
  // and the arm comes to rest at each (plan/time_scaling.hpp). Then the NLP's own path:
  // start, its waypoints, goal; it replaces a straight motion whose tool path is longer
  // (a joint-space line can swing the tool far from the NLP's tool-space path).
  std::vector<Eigen::VectorXd> direct{qa};
  direct.insert(direct.end(), via.begin(), via.end());
  direct.push_back(qb);
  // The joints' ranges: +-2 pi, or a limited joint's limits less their margin.
  const int n = checker.numJoints();
  std::vector<model::Range> ranges;
  for (const auto& joint : checker.chain().joints) ranges.push_back(model::searchRange(joint.limits()));
  std::vector<Eigen::VectorXd> wraps = goalWraps(qb, ranges);
  std::stable_sort(wraps.begin(), wraps.end(),
                   [&](const auto& a, const auto& b) { return (a - qa).squaredNorm() < (b - qa).squaredNorm(); });
  for (const auto& g : wraps) {
    if (termination.stop()) {
      out.stopped = true;
      out.seconds = seconds();
      return out;
    }
    if (chainValid(checker, {qa, g}, &out.states_checked)) {
      out.status = SegmentStatus::Direct;
      out.path = {qa, g};
      if (!via.empty() && checker.toolPathLength(direct) < checker.toolPathLength(out.path) &&
          chainValid(checker, direct, &out.states_checked))
        out.path = direct;
      out.seconds = seconds();
      return out;
    }
  }
  if (!via.empty() && chainValid(checker, direct, &out.states_checked)) {
    out.status = SegmentStatus::Direct;
    out.path = direct;
    out.seconds = seconds();
    return out;
  }

  auto space = std::make_shared<ob::RealVectorStateSpace>(n);
  ob::RealVectorBounds bounds(n);
  for (int j = 0; j < n; ++j) bounds.setLow(j, ranges[j].min), bounds.setHigh(j, ranges[j].max);
  space->setBounds(bounds);
  space->setStateSamplerAllocator(
      [s = localSeed(seed, 1)](const ob::StateSpace* sp) { return std::make_shared<SeededSampler>(sp, s); });
  og::SimpleSetup ss(space);
  const auto si = ss.getSpaceInformation();
  ss.setStateValidityChecker([&](const ob::State* s) { return checker.valid(toEigen(s, n)); });
  si->setMotionValidator(std::make_shared<ConservativeMotionValidator>(si, checker, &out.states_checked));
  ob::ScopedState<> start(space);
  for (int i = 0; i < n; ++i) start[i] = qa[i];
  ss.addStartState(start);
  // The joints turn freely: qb + 2 pi k is the same pose. Every wrap of the goal within
  // the bounds is a goal, so a path may go the other way round a self-collision band.
  auto goals = std::make_shared<ob::GoalStates>(si);
  for (const auto& g : wraps) {
    ob::ScopedState<> gs(space);
    for (int i = 0; i < n; ++i) gs[i] = g[i];
    if (checker.valid(g)) goals->addState(gs);
  }
  ss.setGoal(goals);
  if (options.planner == task::PlannerKind::RrtStar) {
    auto planner = std::make_shared<SeededRrtStar>(si, localSeed(seed, 2));
    planner->setRange(options.range);
    ss.setPlanner(planner);
  } else {
    auto planner = std::make_shared<og::RRTConnect>(si);
    planner->setRange(options.range);
    ss.setPlanner(planner);
  }
  // The planner checks its termination condition once per iteration: counting the checks
  // is the work budget. The wall-clock cap and the run's termination only stop it.
  const run::Termination cap = termination.within(options.time_per_segment);
  int checks = 0;
  const ob::PlannerTerminationCondition ptc([&] {
    if (++checks > options.iterations_per_segment) return true;
    if (cap.stop()) return out.stopped = true;
    return false;
  });
  const ob::PlannerStatus status = ss.solve(ptc);
  out.iterations = std::min(checks, options.iterations_per_segment);
  if (status != ob::PlannerStatus::EXACT_SOLUTION) {
    out.status = SegmentStatus::Failed;
    out.seconds = seconds();
    return out;
  }
  og::PathGeometric path = ss.getSolutionPath();
  SeededSimplifier simplifier(si, localSeed(seed, 3));
  // Counted steps, not a time budget, so the same seed gives the same path.
  simplifier.reduceVertices(path, static_cast<unsigned>(options.simplify_steps));
  simplifier.shortcutPath(path, static_cast<unsigned>(options.simplify_steps));
  // No B-spline smoothing: its many vertices would each be a stop of the timed motion.
  for (const auto* s : path.getStates()) out.path.push_back(toEigen(s, n));
  // Exact ends, whatever the state space rounded: the start, and the wrap of the goal reached.
  out.path.front() = qa;
  const Eigen::VectorXd reached = out.path.back();
  out.path.back() = *std::min_element(wraps.begin(), wraps.end(), [&](const auto& a, const auto& b) {
    return (a - reached).squaredNorm() < (b - reached).squaredNorm();
  });
  if (!chainValid(checker, out.path, &out.states_checked)) {
    out.path.clear();
    out.status = SegmentStatus::Failed;
  } else {
    out.status = SegmentStatus::Planned;
  }
  out.seconds = seconds();
  return out;
}

}  // namespace modsynth::plan
