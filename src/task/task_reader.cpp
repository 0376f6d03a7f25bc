#include "modsynth/task/task_reader.hpp"

#include <filesystem>

#include "modsynth/math/rotation.hpp"
#include "modsynth/model/carried_mass.hpp"
#include "modsynth/model/chain_builder.hpp"
#include "modsynth/model/module_interfaces.hpp"
#include "modsynth/task/catalog_reader.hpp"
#include "modsynth/task/input_error.hpp"
#include "modsynth/task/limits.hpp"
#include "modsynth/task/text_file.hpp"
#include "cobra_task_reader.hpp"
#include "joint_limits_key.hpp"
#include "yaml_value.hpp"

namespace modsynth::task {

using detail::YamlValue;
namespace fs = std::filesystem;

const char* to_string(ObstacleType type) {
  switch (type) {
    case ObstacleType::Sphere: return "sphere";
    case ObstacleType::Box: return "box";
    case ObstacleType::Ground: return "ground";
    case ObstacleType::Halfspace: return "halfspace";
    case ObstacleType::Mesh: return "mesh";
    case ObstacleType::Cylinder: return "cylinder";
  }
  return "?";
}

const char* to_string(PlannerKind kind) {
  switch (kind) {
    case PlannerKind::RrtConnect: return "rrtconnect";
    case PlannerKind::RrtStar: return "rrtstar";
    case PlannerKind::None: return "none";
  }
  return "?";
}

std::optional<PlannerKind> plannerKindFromString(const std::string& name) {
  for (const PlannerKind k : {PlannerKind::RrtConnect, PlannerKind::RrtStar, PlannerKind::None})
    if (name == to_string(k)) return k;
  return std::nullopt;
}

const char* to_string(OnInfeasible value) {
  switch (value) {
    case OnInfeasible::Report: return "report";
    case OnInfeasible::MaxSubtask: return "max-subtask";
    case OnInfeasible::MultiDesign: return "multi-design";
  }
  return "?";
}

namespace {

int readInt(const YamlValue& v, long long min_value, long long max_value) {
  const long long i = v.integer();
  if (i < min_value || i > max_value)
    v.fail("expected an integer from " + std::to_string(min_value) + " to " + std::to_string(max_value) + ", got " +
           std::to_string(i));
  return static_cast<int>(i);
}

constexpr double kCoord = Limits::coordinate;

std::string knownModules(const model::Catalog& c) {
  std::string s;
  for (const auto& m : c.modules) s += (s.empty() ? "" : ", ") + m.name;
  return s;
}

std::string moduleName(const YamlValue& v, const model::Catalog& c) {
  const std::string name = v.string();
  if (c.find(name) == nullptr)
    v.fail("unknown module '" + name + "' in catalog '" + c.name + "'; expected one of: " + knownModules(c));
  return name;
}

// The keys of `robot`, read in two passes: the catalog's names first, then the maps
// keyed by module name.
YamlValue::Map robotMap(const YamlValue& v) {
  return v.map({"modules", "dof", "alphabet", "stock", "eliminate", "joint_limits", "order", "max_carried_mass"});
}

void readRobot(const YamlValue& v, TaskSpec& t, model::ChainOptions chain_options) {
  const auto m = robotMap(v);
  if (auto limits = m.get("joint_limits")) {
    t.robot.joint_limits = detail::readJointLimits(*limits);
    chain_options.joint_limits = t.robot.joint_limits;
    for (const auto& s : t.catalog.modules)
      if ((s.type == model::ModuleType::Actuator || s.type == model::ModuleType::DhModule) &&
          !model::leavesRoom(model::meet(s.position_limits, t.robot.joint_limits)))
        limits->fail("leaves no range for '" + s.name + "', whose position limits are [" +
                     detail::formatNumber(s.position_limits.min) + ", " +
                     detail::formatNumber(s.position_limits.max) + "]");
  }
  if (m.has("modules") == m.has("dof")) v.fail("expected exactly one of 'modules' or 'dof'");
  if (auto e = m.get("eliminate")) t.robot.eliminate = e->boolean();
  if (auto o = m.get("order")) {
    const std::string order = o->string();
    if (order != "strongest-first" && order != "any") o->fail("expected strongest-first or any, got '" + order + "'");
    t.robot.any_order = order == "any";
  }
  if (auto mods = m.get("modules")) {
    const auto items = mods->items();
    if (items.empty()) mods->fail("expected at least one module");
    for (const auto& item : items) t.robot.modules.push_back(moduleName(item, t.catalog));
    try {
      model::buildChain(t.catalog, t.robot.modules, chain_options);
    } catch (const std::invalid_argument& e) {
      mods->fail(e.what());
    }
    if (const auto misfit = model::firstMisfit(t.catalog, t.robot.modules)) items[misfit->index].fail(misfit->why);
  }
  if (auto dof = m.get("dof")) {
    const auto r = dof->map({"min", "max"});
    IntRange range{readInt(r.require("min"), 1, 12), readInt(r.require("max"), 1, 12)};
    if (range.min > range.max) dof->fail("min > max");
    t.robot.dof = range;
  }
  if (auto alpha = m.get("alphabet")) {
    const auto items = alpha->items();
    if (items.empty()) alpha->fail("expected at least one module");
    for (const auto& item : items) t.robot.alphabet.push_back(moduleName(item, t.catalog));
  }
}

// `stock` has free keys (module names), so it is read with its own loop.
void readStock(const YamlValue& v, TaskSpec& t) {
  if (!v.node().IsMap()) v.fail("expected a map of module name to count");
  for (auto it = v.node().begin(); it != v.node().end(); ++it) {
    const YamlValue key(it->first, v.path(), v.file(), {});
    const std::string name = key.string();
    const YamlValue at_key(it->first, v.path() + "." + name, v.file(), {});
    if (t.catalog.find(name) == nullptr)
      at_key.fail("unknown module '" + name + "' in catalog '" + t.catalog.name + "'; expected one of: " +
                  knownModules(t.catalog));
    if (t.robot.stock.count(name)) at_key.fail("duplicate key");
    t.robot.stock[name] = readInt(YamlValue(it->second, v.path() + "." + name, v.file(), {}), 0, 1000);
  }
}

// `max_carried_mass` has free keys too: module name to kg.
void readCarriedMass(const YamlValue& v, TaskSpec& t) {
  if (!v.node().IsMap()) v.fail("expected a map of module name to kg");
  for (auto it = v.node().begin(); it != v.node().end(); ++it) {
    const std::string name = YamlValue(it->first, v.path(), v.file(), {}).string();
    const YamlValue at_key(it->first, v.path() + "." + name, v.file(), {});
    const model::ModuleSpec* spec = t.catalog.find(name);
    if (spec == nullptr)
      at_key.fail("unknown module '" + name + "' in catalog '" + t.catalog.name + "'; expected one of: " +
                  knownModules(t.catalog));
    if (spec->type == model::ModuleType::DhModule) at_key.fail("a dh module has no mass to carry");
    if (t.robot.max_carried_mass.count(name)) at_key.fail("duplicate key");
    t.robot.max_carried_mass[name] =
        YamlValue(it->second, v.path() + "." + name, v.file(), {}).between(0.0, Limits::carried_mass);
  }
}

void readBase(const YamlValue& v, TaskSpec& t) {
  const auto m = v.map({"position", "rpy_deg", "region", "grid"});
  if (auto p = m.get("position")) t.base.position = p->vec3Within(kCoord);
  if (auto r = m.get("rpy_deg")) t.base.rpy_deg = r->vec3Within(3600.0);
  if (m.has("region") && m.has("grid")) v.fail("expected at most one of 'region' or 'grid'");
  if (auto region = m.get("region")) {
    const auto r = region->map({"min", "max"});
    const Eigen::Vector3d lo = r.require("min").vec3Within(kCoord), hi = r.require("max").vec3Within(kCoord);
    if ((lo.array() > hi.array()).any()) region->fail("min > max");
    t.base.region = std::make_pair(lo, hi);
  }
  if (auto grid = m.get("grid")) {
    const auto g = grid->map({"x", "y", "yaw_deg"});
    BaseGrid bg;
    auto within = [](const YamlValue& list, double limit) {
      std::vector<double> out;
      for (const auto& item : list.items()) out.push_back(item.between(-limit, limit));
      return out;
    };
    bg.x = within(g.require("x"), kCoord);
    bg.y = within(g.require("y"), kCoord);
    bg.yaw_deg = g.has("yaw_deg") ? within(g.require("yaw_deg"), 3600.0) : std::vector<double>{0.0};
    if (bg.x.size() * bg.y.size() * bg.yaw_deg.size() > 100000) grid->fail("expected at most 100000 placements");
    if (bg.x.empty()) g.require("x").fail("expected at least one value");
    if (bg.y.empty()) g.require("y").fail("expected at least one value");
    if (bg.yaw_deg.empty()) g.require("yaw_deg").fail("expected at least one value");
    t.base.grid = bg;
  }
}

Target readTarget(const YamlValue& v) {
  const auto m = v.map({"position", "tip_axis", "rpy_deg", "tolerance"});
  Target t;
  t.position = m.require("position").vec3Within(kCoord);
  if (m.has("tip_axis") && m.has("rpy_deg")) v.fail("expected at most one of 'tip_axis' or 'rpy_deg'");
  if (auto a = m.get("tip_axis")) {
    const Eigen::Vector3d axis = math::safeNormalized(a->vec3());  // any finite length, 1e200 too
    if (axis.isZero()) a->fail("expected a non-zero direction");
    t.tip_axis = axis;
  }
  if (auto r = m.get("rpy_deg")) t.rpy_deg = r->vec3Within(3600.0);
  if (auto tol = m.get("tolerance")) {
    const auto tm = tol->map({"position", "angle_deg"});
    if (auto p = tm.get("position")) t.tolerance.position = p->positive(kCoord);
    if (auto a = tm.get("angle_deg")) t.tolerance.angle_deg = a->positive(180.0);
  }
  return t;
}

Obstacle readObstacle(const YamlValue& v, const fs::path& task_dir) {
  if (!v.node().IsMap()) v.map({});  // fails with "expected a map"
  const auto probe =
      v.map({"type", "center", "radius", "length", "size", "rpy_deg", "z", "file", "scale", "point", "normal", "position"});
  const YamlValue type = probe.require("type");
  const std::string t = type.string();
  Obstacle o;
  o.where = v.where();
  if (t == "sphere") {
    const auto m = v.map({"type", "center", "radius"});
    o.type = ObstacleType::Sphere;
    o.center = m.require("center").vec3Within(kCoord);
    o.radius = m.require("radius").between(0.0, kCoord);
  } else if (t == "box") {
    const auto m = v.map({"type", "center", "size", "rpy_deg"});
    o.type = ObstacleType::Box;
    o.center = m.require("center").vec3Within(kCoord);
    const YamlValue size = m.require("size");
    o.size = size.vec3Within(kCoord);
    if ((o.size.array() < 0.0).any()) size.fail("expected 3 numbers >= 0");
    if (auto r = m.get("rpy_deg")) o.rpy_deg = r->vec3Within(3600.0);
  } else if (t == "cylinder") {
    const auto m = v.map({"type", "center", "radius", "length", "rpy_deg"});
    o.type = ObstacleType::Cylinder;
    o.center = m.require("center").vec3Within(kCoord);
    o.radius = m.require("radius").positive(kCoord);
    o.length = m.require("length").positive(kCoord);
    if (auto r = m.get("rpy_deg")) o.rpy_deg = r->vec3Within(3600.0);
  } else if (t == "ground") {
    const auto m = v.map({"type", "z"});
    o.type = ObstacleType::Ground;
    o.z = m.has("z") ? m.require("z").between(-kCoord, kCoord) : 0.0;
  } else if (t == "halfspace") {
    const auto m = v.map({"type", "point", "normal"});
    o.type = ObstacleType::Halfspace;
    o.center = m.require("point").vec3Within(kCoord);
    const YamlValue normal = m.require("normal");
    const Eigen::Vector3d n = normal.vec3Within(kCoord);
    if (!(n.norm() > 1e-9)) normal.fail("expected a non-zero normal");
    o.normal = n.normalized();
  } else if (t == "mesh") {
    const auto m = v.map({"type", "file", "scale", "position", "rpy_deg"});
    o.type = ObstacleType::Mesh;
    const YamlValue file = m.require("file");
    const fs::path path = task_dir / file.string();
    std::error_code ec;
    if (!fs::exists(path, ec)) file.fail("mesh file " + path.string() + " does not exist");
    if (!fs::is_regular_file(path, ec)) file.fail("mesh file " + path.string() + " is not a regular file");
    o.file = path.string();
    o.where = file.where();  // mesh errors found later name the file key
    if (auto s = m.get("scale")) o.scale = s->positiveVec3OrNumber(1e4);
    if (auto p = m.get("position")) o.center = p->vec3Within(kCoord);
    if (auto r = m.get("rpy_deg")) o.rpy_deg = r->vec3Within(3600.0);
  } else {
    type.fail("unknown obstacle type '" + t + "'; expected sphere, box, cylinder, ground, halfspace or mesh");
  }
  return o;
}

model::ChainOptions chainOptionsFor(const TaskSpec& t) {
  model::ChainOptions o;
  o.link_length = t.link_length;
  o.payload = t.payload;
  return o;
}

// A fixed sequence whose modules cannot carry what follows them, at any link length.
void checkLoads(const YamlValue::Map& robot, const TaskSpec& t) {
  model::ChainOptions o = chainOptionsFor(t);
  o.max_carried_mass = t.robot.max_carried_mass;
  const model::Chain chain = model::buildChain(t.catalog, t.robot.modules, o);
  const model::CarriedLimit* l = model::unmeetableLoad(chain);
  if (!l) return;
  const std::string& name = chain.modules[l->module];
  const std::string what = "module " + std::to_string(l->module + 1) + " (" + name + ") carries at least " +
                           detail::formatNumber(model::leastCarriedMass(chain, l->module)) + " kg, more than its " +
                           detail::formatNumber(l->max_mass) + " kg max_carried_mass";
  if (auto c = robot.get("max_carried_mass"))
    if (t.robot.max_carried_mass.count(name)) c->fail(what);
  robot.require("modules").fail(what + " (in its catalog)");
}

}  // namespace

TaskSpec readTaskText(const std::string& yaml_text, const std::string& file, const ReadOptions& options) {
  const YamlValue root = YamlValue::parse(yaml_text, file);
  if (detail::isCobraTask(root)) return detail::readCobraTask(root, file, options);
  if (!options.catalog.empty() && !options.catalog_for_cobra_only)
    throw InputError("--catalog: " + file + " names its own catalog ('catalog:'); --catalog is for CoBRA tasks");
  if (!root.node().IsMap()) root.fail("expected a task: a map with format, catalog, robot and targets");
  const auto m = root.map({"format", "name", "catalog", "robot", "link_length", "base", "targets", "obstacles",
                           "clearance", "payload", "gravity", "waypoints_per_target", "objective", "solver",
                           "planning", "on_infeasible"});
  const fs::path task_dir = fs::path(file).parent_path();
  TaskSpec t;
  t.file = file;
  const YamlValue format = m.require("format");
  if (format.integer() != 1) format.fail("unsupported format version " + format.string() + ", expected 1");
  t.name = m.has("name") ? m.require("name").string() : fs::path(file).stem().string();
  t.name_where = m.has("name") ? m.require("name").where() : file + ": the file's name";
  const YamlValue catalog = m.require("catalog");
  t.catalog_name = catalog.string();
  t.catalog = loadNamedCatalog(t.catalog_name, task_dir.string(), catalog.where());

  // Scalars the chain depends on come before the robot, so a fixed sequence can be built.
  if (auto ll = m.get("link_length")) {
    const auto r = ll->map({"min", "max"});
    if (auto lo = r.get("min")) t.link_length.min = lo->between(0.0, Limits::link_length);
    if (auto hi = r.get("max")) t.link_length.max = hi->between(0.0, Limits::link_length);
    if (t.link_length.min > t.link_length.max) ll->fail("min > max");
  }
  if (auto c = m.get("clearance")) t.clearance = c->between(0.0, Limits::clearance);
  if (auto p = m.get("payload")) t.payload = p->between(0.0, Limits::payload);
  if (auto g = m.get("gravity")) t.gravity = g->vec3Within(Limits::gravity);

  const YamlValue robot = m.require("robot");
  readRobot(robot, t, chainOptionsFor(t));
  const auto robot_keys = robotMap(robot);
  if (auto stock = robot_keys.get("stock")) readStock(*stock, t);
  if (auto carried = robot_keys.get("max_carried_mass")) readCarriedMass(*carried, t);
  if (!t.robot.modules.empty()) checkLoads(robot_keys, t);

  if (auto b = m.get("base")) readBase(*b, t);

  const YamlValue targets = m.require("targets");
  const auto items = targets.items();
  if (items.empty()) targets.fail("expected at least one target");
  if (items.size() > std::size_t(Limits::targets))
    targets.fail("expected at most " + std::to_string(Limits::targets) + " targets, got " + std::to_string(items.size()));
  for (const auto& item : items) t.targets.push_back(readTarget(item));

  if (auto obs = m.get("obstacles")) {
    if (!obs->node().IsNull()) {
      const auto list = obs->items();
      if (list.size() > std::size_t(Limits::obstacles))
        obs->fail("expected at most " + std::to_string(Limits::obstacles) + " obstacles");
      for (const auto& item : list) t.obstacles.push_back(readObstacle(item, task_dir));
    }
  }
  if (auto w = m.get("waypoints_per_target")) {
    t.waypoints_per_target = readInt(*w, 0, Limits::waypoints_per_target);
    const long long total = (static_cast<long long>(t.targets.size()) - 1) * (t.waypoints_per_target + 1) + 1;
    if (total > Limits::waypoints)
      w->fail("with " + std::to_string(t.targets.size()) + " targets that makes " + std::to_string(total) +
              " waypoints; expected at most " + std::to_string(Limits::waypoints));
  }
  if (auto obj = m.get("objective")) {
    const auto o = obj->map({"path", "joints", "torque", "length"});
    if (auto v = o.get("path")) t.objective.path = v->nonNegative();
    if (auto v = o.get("joints")) t.objective.joints = v->nonNegative();
    if (auto v = o.get("torque")) t.objective.torque = v->nonNegative();
    if (auto v = o.get("length")) t.objective.length = v->nonNegative();
  }
  if (auto s = m.get("solver")) {
    const auto o = s->map({"seeds", "time_limit", "rng_seed", "threads", "keep", "rank", "search"});
    if (auto v = o.get("seeds")) t.solver.seeds = readInt(*v, 1, Limits::seeds);
    if (auto v = o.get("time_limit")) t.solver.time_limit = v->positive();
    if (auto v = o.get("rng_seed")) t.solver.rng_seed = v->unsignedInteger();
    if (auto v = o.get("threads")) t.solver.threads = readInt(*v, 0, Limits::threads);
    if (auto v = o.get("keep")) t.solver.keep = readInt(*v, 1, Limits::keep);
    if (auto v = o.get("rank")) {
      const std::string rank = v->string();
      if (rank != "objective" && rank != "effort") v->fail("expected objective or effort, got '" + rank + "'");
      t.solver.rank = rank == "effort" ? SolverSettings::Rank::Effort : SolverSettings::Rank::Objective;
    }
    if (auto v = o.get("search")) {
      const std::string search = v->string();
      if (search != "auto" && search != "race" && search != "genetic")
        v->fail("expected auto, race or genetic, got '" + search + "'");
      t.solver.search_where = v->where();
      t.solver.search = search == "race"      ? SolverSettings::Search::Race
                        : search == "genetic" ? SolverSettings::Search::Genetic
                                              : SolverSettings::Search::Auto;
    }
  }
  if (auto p = m.get("planning")) {
    const auto o = p->map({"planner", "iterations_per_segment", "time_per_segment", "refine_rounds",
                                "design_attempts", "torque_limit"});
    if (auto v = o.get("torque_limit")) {
      const std::string s = v->string();
      if (s == "continuous") t.planning.torque_limit = TorqueLimit::Continuous;
      else if (s == "peak") t.planning.torque_limit = TorqueLimit::Peak;
      else v->fail("expected continuous or peak, got '" + s + "'");
    }
    if (auto v = o.get("planner")) {
      const auto kind = plannerKindFromString(v->string());
      if (!kind) v->fail("expected rrtconnect, rrtstar or none, got '" + v->string() + "'");
      t.planning.planner = *kind;
    }
    if (auto v = o.get("iterations_per_segment"))
      t.planning.iterations_per_segment = readInt(*v, 1, Limits::planner_iterations);
    if (auto v = o.get("time_per_segment")) t.planning.time_per_segment = v->positive();
    if (auto v = o.get("refine_rounds")) t.planning.refine_rounds = readInt(*v, 0, 100);
    if (auto v = o.get("design_attempts")) t.planning.design_attempts = readInt(*v, 1, 100);
  }
  if (auto v = m.get("on_infeasible")) {
    const std::string s = v->string();
    if (s == "report") t.on_infeasible = OnInfeasible::Report;
    else if (s == "max-subtask") t.on_infeasible = OnInfeasible::MaxSubtask;
    else if (s == "multi-design") t.on_infeasible = OnInfeasible::MultiDesign;
    else v->fail("expected report, max-subtask or multi-design, got '" + s + "'");
  }
  return t;
}

TaskSpec readTaskFile(const std::string& path, const ReadOptions& options) {
  return readTaskText(readTextFile(path, "task file", FileLimits::task), path, options);
}

}  // namespace modsynth::task
