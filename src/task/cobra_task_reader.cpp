#include "cobra_task_reader.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>

#include <Eigen/Geometry>

#include "modsynth/math/rotation.hpp"
#include "modsynth/task/catalog_reader.hpp"
#include "modsynth/task/input_error.hpp"
#include "modsynth/task/limits.hpp"

namespace modsynth::task::detail {

namespace fs = std::filesystem;

Eigen::Isometry3d readPose(const YamlValue& v) {
  const auto rows = v.items();
  if (rows.size() != 4) v.fail("expected a 4x4 transform (4 rows of 4 numbers), got " + std::to_string(rows.size()) + " rows");
  Eigen::Matrix4d m;
  for (int r = 0; r < 4; ++r) {
    const std::vector<double> row = rows[r].numbers();
    if (row.size() != 4) rows[r].fail("expected 4 numbers, got " + std::to_string(row.size()));
    for (int c = 0; c < 4; ++c) m(r, c) = row[c];
  }
  if ((m.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).cwiseAbs().maxCoeff() > 1e-9) rows[3].fail("expected 0 0 0 1");
  const Eigen::Matrix3d R = m.topLeftCorner<3, 3>();
  if ((R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-6 || R.determinant() < 0.0)
    v.fail("expected a rotation (orthonormal, determinant 1) in the upper left 3x3");
  if (m.col(3).head<3>().cwiseAbs().maxCoeff() > Limits::coordinate)
    v.fail("expected a translation within " + formatNumber(Limits::coordinate) + " m");
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = R;
  T.translation() = m.col(3).head<3>();
  return T;
}

namespace {

constexpr double kRadToDeg = 180.0 / M_PI;
constexpr const char* kDefaultCatalog = "hebi-x";
/// The levels a CoBRA task is searched over: it names no robot.
constexpr IntRange kDefaultDof{1, 10};

// What a CoBRA tolerance becomes: the largest ball of positions and of rotations inside
// every projection's intervals, about an offset from the nominal position.
struct BallTolerance {
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();  ///< world axes
  double radius = INFINITY;                          ///< m
  bool position_bounded = false;
  double angle = INFINITY;  ///< rad
  bool orientation_bounded = false;
};

std::pair<double, double> readInterval(const YamlValue& v) {
  const std::vector<double> lh = v.numbers();
  if (lh.size() != 2) v.fail("expected [lower, upper], got " + std::to_string(lh.size()) + " numbers");
  if (lh[0] > lh[1]) v.fail("lower > upper");
  return {lh[0], lh[1]};
}

// An angle interval that restricts nothing, or a refusal: a wedge of directions has no
// ball about the nominal inside it.
void requireFullAngle(const YamlValue& v, const std::string& projection, double lo, double hi, double full_lo,
                      double full_hi) {
  if (lo <= full_lo + 1e-9 && hi >= full_hi - 1e-9) return;
  v.fail("a " + projection + " interval narrower than [" + formatNumber(full_lo) + ", " + formatNumber(full_hi) +
         "] is not supported (modsynth meets a tolerance as a ball about the nominal pose)");
}

// One projection of a tolerated pose: its name, its interval, whether its frame is the
// world's (else the nominal's), and where each was read.
struct Projection {
  std::string name;
  double lo, hi;
  bool world;
  YamlValue name_at, interval_at;
};

// A tolerated pose as written: the nominal and its projections (`tolerance`, where given,
// for messages about all of them).
struct ToleratedPose {
  Eigen::Isometry3d nominal = Eigen::Isometry3d::Identity();
  std::vector<Projection> projections;
  std::optional<YamlValue> tolerance;
};

ToleratedPose readToleratedPose(const YamlValue& v) {
  const auto m = v.map({"nominal", "nominalParent", "toleranceProjection", "tolerance", "toleranceFrame"});
  if (auto parent = m.get("nominalParent"))
    if (parent->string() != "world") parent->fail("only 'world' is supported as the nominal's parent frame");
  ToleratedPose p;
  p.nominal = readPose(m.require("nominal"));
  const auto projections = m.get("toleranceProjection");
  p.tolerance = m.get("tolerance");
  if (!projections && !p.tolerance) return p;
  if (!projections || !p.tolerance) v.fail("expected both toleranceProjection and tolerance, or neither");
  const auto names = projections->items();
  const auto intervals = p.tolerance->items();
  if (names.size() != intervals.size())
    p.tolerance->fail("expected one interval per projection (" + std::to_string(names.size()) + "), got " +
                      std::to_string(intervals.size()));
  std::vector<bool> world(names.size(), false);
  if (auto f = m.get("toleranceFrame")) {
    const auto items = f->items();
    if (items.size() != names.size()) f->fail("expected one frame per projection");
    for (std::size_t i = 0; i < items.size(); ++i) {
      const std::string frame = items[i].string();
      if (frame != "nominal" && frame != "world") items[i].fail("expected nominal or world");
      world[i] = frame == "world";
    }
  }
  for (std::size_t i = 0; i < names.size(); ++i) {
    const auto [lo, hi] = readInterval(intervals[i]);
    p.projections.push_back({names[i].string(), lo, hi, world[i], names[i], intervals[i]});
  }
  return p;
}

BallTolerance ballInside(const ToleratedPose& pose) {
  BallTolerance b;
  const Eigen::Isometry3d& nominal = pose.nominal;
  Eigen::Vector3d offset_nominal = Eigen::Vector3d::Zero(), offset_world = Eigen::Vector3d::Zero();
  // r_sph, r_cyl: the ball's centre plus its radius stays inside (r_cyl: across its
  // axis, the z of its frame).
  double sphere_limit = INFINITY, cylinder_limit = INFINITY;
  bool cylinder_in_world = false;
  for (const Projection& pr : pose.projections) {
    const std::string& p = pr.name;
    const double lo = pr.lo, hi = pr.hi;
    const YamlValue& at = pr.interval_at;
    if (p == "x" || p == "y" || p == "z") {
      const int axis = p[0] - 'x';
      (pr.world ? offset_world : offset_nominal)[axis] = 0.5 * (lo + hi);
      b.radius = std::min(b.radius, 0.5 * (hi - lo));
      b.position_bounded = true;
    } else if (p == "r_sph" || p == "r_cyl") {
      if (lo > 0.0) at.fail("a " + p + " interval that leaves out the nominal position is not supported");
      if (p == "r_sph") {
        sphere_limit = std::min(sphere_limit, hi);
      } else {
        cylinder_limit = std::min(cylinder_limit, hi);
        cylinder_in_world = pr.world;
      }
      b.position_bounded = true;
    } else if (p == "phi_cyl" || p == "phi_sph") {
      requireFullAngle(at, p, lo, hi, -M_PI, M_PI);
    } else if (p == "theta") {
      requireFullAngle(at, p, lo, hi, 0.0, M_PI);
    } else if (p == "Theta_R") {
      if (lo > 0.0) at.fail("a Theta_R interval that leaves out the nominal orientation is not supported");
      b.angle = std::min(b.angle, hi);
      b.orientation_bounded = true;
    } else if (p == "N_x" || p == "N_y" || p == "N_z") {
      if (lo <= -M_PI && hi >= M_PI) continue;  // this axis is free
      if (lo > 0.0 || hi < 0.0) at.fail("a " + p + " interval that leaves out the nominal orientation is not supported");
      b.angle = std::min(b.angle, std::min(-lo, hi));  // |rotation vector| <= a bounds each component by a
      b.orientation_bounded = true;
    } else {
      pr.name_at.fail("unknown tolerance projection '" + p +
                    "'; expected x, y, z, r_cyl, phi_cyl, r_sph, theta, phi_sph, Theta_R, N_x, N_y or N_z");
    }
  }
  b.offset = nominal.linear() * offset_nominal + offset_world;
  if (std::isfinite(sphere_limit)) b.radius = std::min(b.radius, sphere_limit - b.offset.norm());
  if (std::isfinite(cylinder_limit)) {
    const Eigen::Vector3d in_frame = cylinder_in_world ? b.offset : Eigen::Vector3d(nominal.linear().transpose() * b.offset);
    b.radius = std::min(b.radius, cylinder_limit - in_frame.head<2>().norm());
  }
  if (b.position_bounded && !(b.radius > 0.0))
    pose.tolerance->fail("leaves no ball of positions about the nominal pose (a zero-width interval, or an offset beyond "
                 "the radius)");
  if (b.orientation_bounded && !(b.angle > 0.0)) pose.tolerance->fail("leaves no rotation about the nominal orientation");
  return b;
}

Target targetOf(const YamlValue& goal_pose) {
  const ToleratedPose pose = readToleratedPose(goal_pose);
  const BallTolerance ball = ballInside(pose);
  if (!ball.position_bounded)
    goal_pose.fail("expected a position tolerance (x, y, z, r_cyl or r_sph): modsynth's targets are positions");
  Target t;
  t.position = pose.nominal.translation() + ball.offset;
  if ((t.position.cwiseAbs().array() > Limits::coordinate).any())
    goal_pose.fail("expected a position within " + formatNumber(Limits::coordinate) + " m");
  t.tolerance.position = std::min(ball.radius, Limits::coordinate);
  if (ball.orientation_bounded) {
    t.rpy_deg = math::rpyFromRotation(pose.nominal.linear()) * kRadToDeg;
    t.tolerance.angle_deg = std::min(ball.angle * kRadToDeg, 180.0);
  }
  return t;
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

// One collision geometry of an obstacle, in world coordinates (CoBRA gives world poses).
std::optional<Obstacle> readGeometry(const YamlValue& v, const fs::path& package_dir) {
  const auto m = v.map({"type", "pose", "parameters"});
  const YamlValue type = m.require("type");
  const std::string kind = lower(type.string());
  if (kind == "empty") return std::nullopt;
  Obstacle o;
  o.where = v.where();
  const Eigen::Isometry3d pose = m.has("pose") ? readPose(m.require("pose")) : Eigen::Isometry3d::Identity();
  o.center = pose.translation();
  o.rpy_deg = math::rpyFromRotation(pose.linear()) * kRadToDeg;
  const YamlValue params = m.require("parameters");
  auto length = [&](const YamlValue::Map& p, const char* key) { return p.require(key).positive(Limits::coordinate); };
  if (kind == "box") {
    const auto p = params.map({"x", "y", "z"});
    o.type = ObstacleType::Box;
    o.size = {length(p, "x"), length(p, "y"), length(p, "z")};
  } else if (kind == "sphere") {
    const auto p = params.map({"r"});
    o.type = ObstacleType::Sphere;
    o.radius = length(p, "r");
  } else if (kind == "cylinder") {
    const auto p = params.map({"r", "z"});
    o.type = ObstacleType::Cylinder;
    o.radius = length(p, "r");
    o.length = length(p, "z");
  } else if (kind == "mesh") {
    const auto p = params.map({"file", "scale"});
    o.type = ObstacleType::Mesh;
    const YamlValue file = p.require("file");
    const fs::path path = package_dir / file.string();
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) file.fail("mesh file " + path.string() + " does not exist or is not a regular file");
    o.file = path.string();
    o.where = file.where();
    if (auto s = p.get("scale")) o.scale = s->positiveVec3OrNumber(1e4);
  } else {
    type.fail("unknown geometry type '" + type.string() + "'; expected box, sphere, cylinder, mesh or empty");
  }
  return o;
}

void readObstacles(const YamlValue& list, const fs::path& package_dir, TaskSpec& t) {
  for (const auto& item : list.items()) {
    const auto m = item.openMap();
    const YamlValue collision = m.require("collision");
    const std::vector<YamlValue> geometries =
        collision.node().IsSequence() ? collision.items() : std::vector<YamlValue>{collision};
    for (const auto& g : geometries)
      if (auto o = readGeometry(g, package_dir)) {
        if (t.obstacles.size() >= std::size_t(Limits::obstacles))
          g.fail("expected at most " + std::to_string(Limits::obstacles) + " obstacle geometries");
        t.obstacles.push_back(*o);
      }
  }
}

struct Goal {
  std::string id;
  std::optional<Target> target;  ///< at, reach (returnTo: once the goals are in order)
  double pause = 0.0;            ///< s: a pause's duration
  /// returnTo: the goal it returns to (empty: the start), and where it was read.
  std::optional<std::string> return_to;
  std::optional<YamlValue> return_where;
};

std::vector<Goal> readGoals(const YamlValue& list) {
  std::vector<Goal> goals;
  std::set<std::string> ids;
  const auto items = list.items();
  if (items.empty()) list.fail("expected at least one goal: modsynth designs an arm for a task's goals");
  if (items.size() > std::size_t(Limits::targets)) list.fail("expected at most " + std::to_string(Limits::targets) + " goals");
  for (const auto& item : items) {
    const auto m = item.openMap();
    const YamlValue id = m.require("ID");
    Goal g;
    g.id = id.string();
    if (!ids.insert(g.id).second) id.fail("duplicate goal ID '" + g.id + "'");
    const YamlValue type = m.require("type");
    const std::string kind = type.string();
    if (auto c = m.get("constraints"))
      if (!c->items().empty()) c->fail("constraints of a single goal are not supported");
    if (kind == "at" || kind == "reach") {
      // modsynth's motions rest at every target, so an `at` is met as a `reach`.
      g.target = targetOf(m.require("goalPose"));
    } else if (kind == "pause") {
      g.pause = m.require("duration").between(0.0, 1e4);
    } else if (kind == "returnTo") {
      const auto to = m.get("returnToGoal");
      g.return_to = to ? to->string() : "";
      g.return_where = to ? *to : type;
    } else if (kind == "follow") {
      type.fail("goals of type 'follow' are not supported yet; modsynth reads at, reach, returnTo and pause goals");
    } else {
      type.fail("unknown goal type '" + kind + "'; modsynth reads at, reach, returnTo and pause goals");
    }
    goals.push_back(g);
  }
  return goals;
}

// allGoalsFulfilledInOrder: the goals it names take their places among the listed
// goals' positions in its order; the others keep theirs.
void orderGoals(const YamlValue& order, std::vector<Goal>& goals) {
  std::vector<std::string> wanted;
  std::set<std::string> seen;
  for (const auto& item : order.items()) {
    const std::string id = item.string();
    if (std::none_of(goals.begin(), goals.end(), [&](const Goal& g) { return g.id == id; }))
      item.fail("no goal has the ID '" + id + "'");
    if (!seen.insert(id).second) item.fail("goal '" + id + "' is named twice");
    wanted.push_back(id);
  }
  std::vector<std::size_t> slots;
  for (std::size_t i = 0; i < goals.size(); ++i)
    if (seen.count(goals[i].id)) slots.push_back(i);
  std::vector<Goal> out = goals;
  for (std::size_t k = 0; k < slots.size(); ++k)
    out[slots[k]] = *std::find_if(goals.begin(), goals.end(), [&](const Goal& g) { return g.id == wanted[k]; });
  goals = out;
}

// basePlacement: the nominal pose, and a box of positions where the tolerance gives
// Cartesian intervals in world axes (the nominal's rotation kept); any other tolerance
// is met by the nominal pose itself.
void readBasePlacement(const YamlValue& v, TaskSpec& t) {
  const ToleratedPose pose = readToleratedPose(v);
  const Eigen::Isometry3d& nominal = pose.nominal;
  t.base.position = nominal.translation();
  t.base.rpy_deg = math::rpyFromRotation(nominal.linear()) * kRadToDeg;
  const bool aligned = nominal.linear().isApprox(Eigen::Matrix3d::Identity(), 1e-12);
  Eigen::Vector3d lo = nominal.translation(), hi = nominal.translation();
  bool any = false;
  for (const Projection& p : pose.projections) {
    if ((p.name == "x" || p.name == "y" || p.name == "z") && (aligned || p.world) && p.lo <= 0.0 && p.hi >= 0.0) {
      const int axis = p.name[0] - 'x';
      lo[axis] += std::max(p.lo, -Limits::coordinate), hi[axis] += std::min(p.hi, Limits::coordinate);
      any = true;
    }
  }
  if (any && (hi - lo).maxCoeff() > 0.0) t.base.region = std::make_pair(lo, hi);
}

void readConstraints(const YamlValue& list, TaskSpec& t, std::vector<Goal>& goals) {
  for (const auto& item : list.items()) {
    const auto m = item.openMap();
    const YamlValue type = m.require("type");
    const std::string kind = type.string();
    if (kind == "joint") {
      // Every design keeps its joints' position, speed, acceleration and torque limits.
      for (const auto& part : m.require("parts").items()) {
        const std::string p = part.string();
        if (p != "q" && p != "dq" && p != "ddq" && p != "tau") part.fail("unknown joint limit '" + p + "'; expected q, dq, ddq or tau");
      }
    } else if (kind == "selfCollisionFree" || kind == "collisionFree" || kind == "allGoalsFulfilled") {
      // What every design meets anyway.
    } else if (kind == "allGoalsFulfilledInOrder") {
      orderGoals(m.require("order"), goals);
    } else if (kind == "basePlacement") {
      readBasePlacement(m.require("pose"), t);
    } else {
      type.fail("constraint type '" + kind +
                "' is not supported; modsynth reads joint, selfCollisionFree, collisionFree, allGoalsFulfilled, "
                "allGoalsFulfilledInOrder and basePlacement");
    }
  }
}

// Where the task's files are: the folder the task's ID is a path in (a task is
// <package>/<ID>.json), else the task file's folder.
fs::path packageDir(const std::string& file, const std::string& id) {
  const fs::path task = fs::path(file).lexically_normal();
  fs::path stem = task;
  stem.replace_extension();
  const fs::path id_path = fs::path(id).lexically_normal();
  std::vector<fs::path> parts(stem.begin(), stem.end()), id_parts(id_path.begin(), id_path.end());
  if (!id_parts.empty() && id_parts.size() <= parts.size() &&
      std::equal(id_parts.rbegin(), id_parts.rend(), parts.rbegin())) {
    fs::path dir;
    for (std::size_t i = 0; i + id_parts.size() < parts.size(); ++i) dir /= parts[i];
    return dir;
  }
  return task.parent_path();
}

}  // namespace

bool isCobraTask(const YamlValue& root) {
  return root.node().IsMap() && root.node()["header"] && !root.node()["format"];
}

TaskSpec readCobraTask(const YamlValue& root, const std::string& file, const ReadOptions& options) {
  const auto m = root.map({"header", "frames", "obstacles", "objects", "constraints", "goals"});
  TaskSpec t;
  t.file = file;
  CobraTask cobra;
  const auto header = m.require("header").openMap();
  const YamlValue id = header.require("ID");
  cobra.id = id.string();
  t.name = cobra.id;
  std::replace(t.name.begin(), t.name.end(), '/', '-');
  t.name_where = id.where();
  if (auto v = header.get("version")) cobra.version = v->string();
  if (auto dt = header.get("timeStepSize")) cobra.time_step = dt->positive(10.0);
  if (auto g = header.get("gravity")) t.gravity = g->vec3Within(Limits::gravity);
  if (auto objects = m.get("objects"))
    if (!objects->node().IsNull() && !objects->items().empty())
      objects->fail("objects (for pick and place goals) are not supported");

  t.catalog_name = options.catalog.empty() ? kDefaultCatalog : options.catalog;
  t.catalog = loadNamedCatalog(t.catalog_name, "", "--catalog");
  cobra.module_set = t.catalog.name;
  t.robot.dof = kDefaultDof;

  const fs::path package = packageDir(file, cobra.id);
  if (auto obs = m.get("obstacles"))
    if (!obs->node().IsNull()) readObstacles(*obs, package, t);
  std::vector<Goal> goals = readGoals(m.require("goals"));
  if (auto c = m.get("constraints"))
    if (!c->node().IsNull()) readConstraints(*c, t, goals);
  // A returnTo goal: the pose of the goal it returns to, reached in the same joint
  // state (the motion starts at the first target: the start is its state).
  std::map<std::string, int> target_of;
  for (auto& g : goals) {
    if (g.return_to) {
      const std::string& to = *g.return_to;
      const auto it = target_of.find(to);
      if (to.empty() ? t.targets.empty() : it == target_of.end())
        g.return_where->fail(to.empty() ? std::string("expected an at or reach goal before a return to the start")
                                        : "expected the ID of an at or reach goal before it, got '" + to + "'");
      const int target = to.empty() ? 0 : it->second;
      g.target = t.targets.at(target);
      cobra.returns.push_back({static_cast<int>(t.targets.size()), target});
    }
    if (g.target) {
      target_of.emplace(g.id, static_cast<int>(t.targets.size()));
      t.targets.push_back(*g.target);
      cobra.goal_ids.push_back(g.id);
    } else {
      cobra.pauses.push_back({g.id, g.pause, static_cast<int>(t.targets.size()) - 1});
    }
  }
  if (t.targets.empty()) m.require("goals").fail("expected at least one at or reach goal: modsynth designs an arm for its goals");
  // As many waypoints between targets as a task file may have in all.
  const long long gaps = static_cast<long long>(t.targets.size()) - 1;
  if (gaps > 0) t.waypoints_per_target = static_cast<int>(std::min<long long>(4, (Limits::waypoints - 1) / gaps - 1));
  t.cobra = cobra;
  return t;
}

}  // namespace modsynth::task::detail
