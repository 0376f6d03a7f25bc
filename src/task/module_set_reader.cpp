#include "module_set_reader.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <optional>
#include <set>

#include <Eigen/Geometry>

#include "cobra_task_reader.hpp"
#include "modsynth/task/input_error.hpp"
#include "modsynth/task/text_file.hpp"
#include "yaml_value.hpp"

namespace modsynth::task::detail {

namespace fs = std::filesystem;

namespace {

using model::ComposedStep;

constexpr std::size_t kMeshBytes = std::size_t(64) << 20;
constexpr double kPointCapsule = 1e-6;  // m: a sphere's capsule length
constexpr double kMaxSize = 100.0;      // m: the largest a module's geometry may reach

// A body's collision geometry: capsules that hold it, and its bounding box (body frame).
struct Extent {
  std::vector<model::BodyCapsule> capsules;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = Eigen::Vector3d::Constant(-INFINITY);
  void add(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double r) {
    capsules.push_back({a, b, r});
    lo = lo.cwiseMin(a.cwiseMin(b) - Eigen::Vector3d::Constant(r));
    hi = hi.cwiseMax(a.cwiseMax(b) + Eigen::Vector3d::Constant(r));
  }
  // A box of half edges h (its own frame `pose`): the capsule along its longest axis
  // whose radius is the half diagonal across the other two.
  void addBox(const Eigen::Isometry3d& pose, const Eigen::Vector3d& h) {
    int k = 0;
    h.maxCoeff(&k);
    const Eigen::Vector3d e = h[k] * Eigen::Vector3d::Unit(k);
    add(pose * (-e), pose * e, std::sqrt(h.squaredNorm() - h[k] * h[k]));
  }
};

struct RawConnector {
  model::ModuleConnector connector;
  Eigen::Isometry3d pose;  // in its body's frame
  std::string body;
};

struct RawBody {
  double mass = 0.0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
  Extent extent;
};

// A number, or Timor's "Infinity" / "-Infinity" (JSON has no infinity).
double numberOrInfinity(const YamlValue& v) {
  if (v.node().IsScalar()) {
    const std::string s = v.node().Scalar();
    if (s == "Infinity" || s == "inf" || s == ".inf") return INFINITY;
    if (s == "-Infinity" || s == "-inf" || s == "-.inf") return -INFINITY;
  }
  return v.number();
}

double readOr(const YamlValue::Map& m, const char* key, double otherwise) {
  const auto v = m.get(key);
  return v ? numberOrInfinity(*v) : otherwise;
}

std::vector<Eigen::Vector3d> vrmlPoints(const std::string& text) {
  std::vector<Eigen::Vector3d> out;
  std::size_t at = 0;
  while ((at = text.find("point", at)) != std::string::npos) {
    at += 5;
    const std::size_t open = text.find_first_not_of(" \t\r\n", at);
    if (open == std::string::npos || text[open] != '[') continue;
    const std::size_t close = text.find(']', open);
    if (close == std::string::npos) break;
    std::vector<double> v;
    const std::string block = text.substr(open + 1, close - open - 1);
    const char* p = block.c_str();
    while (*p) {
      char* end = nullptr;
      const double x = std::strtod(p, &end);
      if (end == p) {
        ++p;
        continue;
      }
      v.push_back(x);
      p = end;
    }
    for (std::size_t i = 0; i + 2 < v.size(); i += 3) out.emplace_back(v[i], v[i + 1], v[i + 2]);
    at = close;
  }
  return out;
}

std::vector<Eigen::Vector3d> stlPoints(const std::string& text) {
  std::vector<Eigen::Vector3d> out;
  const bool ascii = text.rfind("solid", 0) == 0 && text.find("facet") != std::string::npos;
  if (ascii) {
    std::size_t at = 0;
    while ((at = text.find("vertex", at)) != std::string::npos) {
      at += 6;
      const char* p = text.c_str() + at;
      char* end = nullptr;
      Eigen::Vector3d x;
      for (int k = 0; k < 3; ++k, p = end) x[k] = std::strtod(p, &end);
      out.push_back(x);
    }
    return out;
  }
  if (text.size() < 84) return out;
  std::uint32_t n = 0;
  std::memcpy(&n, text.data() + 80, 4);
  if (text.size() < 84 + std::size_t(n) * 50) return out;
  for (std::uint32_t t = 0; t < n; ++t)
    for (int k = 0; k < 3; ++k) {
      float f[3];
      std::memcpy(f, text.data() + 84 + std::size_t(t) * 50 + 12 + 12 * k, 12);
      out.emplace_back(f[0], f[1], f[2]);
    }
  return out;
}

// One collision geometry of a body, into `extent` (body frame).
void readGeometry(const YamlValue& g, const fs::path& folder, Extent& extent) {
  const auto m = g.openMap();
  const std::string type = m.require("type").string();
  if (type == "empty") return;
  const Eigen::Isometry3d pose = m.has("pose") ? readPose(m.require("pose")) : Eigen::Isometry3d::Identity();
  const YamlValue params = m.require("parameters");
  const auto p = params.openMap();
  if (type == "box") {
    extent.addBox(pose, Eigen::Vector3d(0.5 * p.require("x").between(0.0, kMaxSize), 0.5 * p.require("y").between(0.0, kMaxSize),
                                        0.5 * p.require("z").between(0.0, kMaxSize)));
  } else if (type == "cylinder") {
    const double r = p.require("r").between(0.0, kMaxSize), h = 0.5 * p.require("z").between(0.0, kMaxSize);
    extent.add(pose * Eigen::Vector3d(0, 0, -h), pose * Eigen::Vector3d(0, 0, h), r);
  } else if (type == "sphere") {
    // A capsule of a micrometre's length: every check measures a segment's capsule.
    const Eigen::Vector3d c = pose.translation(), dz(0, 0, 0.5 * kPointCapsule);
    extent.add(c - dz, c + dz, p.require("r").between(0.0, kMaxSize));
  } else if (type == "mesh") {
    const YamlValue file = p.require("file");
    const std::string name = file.string();
    Eigen::Vector3d scale = Eigen::Vector3d::Ones();
    if (const auto s = p.get("scale")) scale = s->positiveVec3OrNumber(1e3);
    const fs::path path = folder / name;
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    if (ext != ".wrl" && ext != ".stl")
      file.fail("expected a collision mesh modsynth reads (.wrl or .stl), got '" + name + "'");
    const std::string text = readTextFile(path.string(), "collision mesh", kMeshBytes);
    const auto points = ext == ".wrl" ? vrmlPoints(text) : stlPoints(text);
    if (points.empty()) file.fail("'" + path.string() + "' has no vertices modsynth can read");
    // Its bounding box in the body's axes, as a box.
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = -lo;
    for (const auto& x : points) {
      const Eigen::Vector3d y = pose * scale.cwiseProduct(x);
      if (!(y.cwiseAbs().maxCoeff() <= kMaxSize))
        file.fail("'" + path.string() + "' has a vertex that is not a number within " + formatNumber(kMaxSize) + " m");
      lo = lo.cwiseMin(y);
      hi = hi.cwiseMax(y);
    }
    Eigen::Isometry3d center = Eigen::Isometry3d::Identity();
    center.translation() = 0.5 * (lo + hi);
    extent.addBox(center, 0.5 * (hi - lo));
  } else {
    m.require("type").fail("expected box, cylinder, sphere, mesh or empty, got '" + type + "'");
  }
}

std::vector<YamlValue> oneOrMany(const YamlValue& v) {
  if (v.node().IsSequence()) return v.items();
  return {v};
}

void pushFixed(std::vector<ComposedStep>& steps, const Eigen::Isometry3d& F) {
  // Two fixed steps in a row are one.
  if (!steps.empty() && steps.back().kind == ComposedStep::Kind::Fixed) {
    steps.back().translation += steps.back().rotation * F.translation();
    steps.back().rotation = steps.back().rotation * F.linear();
    return;
  }
  ComposedStep s;
  s.kind = ComposedStep::Kind::Fixed;
  s.rotation = F.linear();
  s.translation = F.translation();
  steps.push_back(s);
}

// One module, or nullopt with the reason in `why`.
std::optional<model::ModuleSpec> readModule(const YamlValue& module, const fs::path& folder, std::string& why) {
  const auto m = module.openMap();
  const auto header = m.require("header").openMap();
  model::ModuleSpec spec;
  spec.type = model::ModuleType::Composed;
  spec.name = header.require("ID").string();
  std::map<std::string, RawBody> bodies;
  std::vector<std::string> body_order;
  std::vector<RawConnector> connectors;
  for (const YamlValue& b : m.require("bodies").items()) {
    const auto bm = b.openMap();
    const std::string id = bm.require("ID").string();
    if (bodies.count(id)) bm.require("ID").fail("body '" + id + "' appears twice");
    RawBody& body = bodies[id];
    body_order.push_back(id);
    if (const auto v = bm.get("mass")) body.mass = v->between(0.0, 1e4);
    if (const auto v = bm.get("r_com")) body.com = v->vec3Within(kMaxSize);
    if (const auto v = bm.get("inertia")) {
      const auto rows = v->items();
      if (rows.size() != 3) v->fail("expected a 3x3 matrix");
      for (int r = 0; r < 3; ++r) {
        const auto row = rows[r].numbers();
        if (row.size() != 3) rows[r].fail("expected 3 numbers");
        for (int c = 0; c < 3; ++c) body.inertia(r, c) = row[c];
      }
    }
    if (const auto c = bm.get("connectors"))
      for (const YamlValue& cv : c->items()) {
        const auto cm = cv.openMap();
        RawConnector rc;
        rc.connector.id = cm.require("ID").string();
        rc.connector.gender = cm.has("gender") ? cm.require("gender").string() : "h";
        if (rc.connector.gender == "female") rc.connector.gender = "f";
        if (rc.connector.gender == "male") rc.connector.gender = "m";
        if (rc.connector.gender == "hermaphroditic") rc.connector.gender = "h";
        if (rc.connector.gender != "f" && rc.connector.gender != "m" && rc.connector.gender != "h")
          cm.require("gender").fail("expected f, m or h");
        rc.connector.type = cm.has("type") ? cm.require("type").string() : "";
        if (const auto sz = cm.get("size")) rc.connector.size = sz->numbers();
        rc.pose = cm.has("pose") ? readPose(cm.require("pose")) : Eigen::Isometry3d::Identity();
        rc.body = id;
        connectors.push_back(rc);
      }
    if (const auto g = bm.get("collision"))
      for (const YamlValue& gv : oneOrMany(*g)) readGeometry(gv, folder, body.extent);
  }
  if (connectors.size() != 2) {
    why = "it has " + std::to_string(connectors.size()) + " connectors (modsynth builds serial arms: two per module)";
    return std::nullopt;
  }
  // In: the base connector, else the female one (Timor's modules point m outwards).
  int in = 0;
  if (connectors[1].connector.type == "base" || (connectors[0].connector.type != "base" &&
                                                 connectors[1].connector.gender == "f" &&
                                                 connectors[0].connector.gender != "f"))
    in = 1;
  const RawConnector &cin = connectors[in], &cout = connectors[1 - in];
  spec.connector_in = cin.connector;
  spec.connector_out = cout.connector;

  struct RawJoint {
    std::string parent, child, type;
    Eigen::Isometry3d to_joint, to_child;
    model::ComposedJoint joint;
  };
  std::vector<RawJoint> joints;
  if (const auto js = m.get("joints"))
    for (const YamlValue& jv : js->items()) {
      const auto jm = jv.openMap();
      RawJoint j;
      j.parent = jm.require("parent").string();
      j.child = jm.require("child").string();
      j.type = jm.has("type") ? jm.require("type").string() : "revolute";
      for (const auto* name : {&j.parent, &j.child})
        if (!bodies.count(*name)) jm.require(name == &j.parent ? "parent" : "child").fail("no body '" + *name + "'");
      j.to_joint = jm.has("poseParent") ? readPose(jm.require("poseParent")) : Eigen::Isometry3d::Identity();
      j.to_child = jm.has("poseChild") ? readPose(jm.require("poseChild")) : Eigen::Isometry3d::Identity();
      if (jm.has("passive") && jm.require("passive").boolean()) j.type = "passive";
      model::ComposedJoint& cj = j.joint;
      if (const auto lv = jm.get("limits")) {
        const auto l = lv->openMap();
        cj.position_limits = {readOr(l, "positionLower", -INFINITY), readOr(l, "positionUpper", INFINITY)};
        cj.peak_torque = readOr(l, "peakTorque", INFINITY);
        cj.max_speed = readOr(l, "velocity", INFINITY);
        cj.max_acceleration = readOr(l, "acceleration", INFINITY);
      }
      const double gear = readOr(jm, "gearRatio", 1.0), motor = readOr(jm, "motorInertia", 0.0);
      cj.rotor_inertia = gear * gear * motor;
      cj.friction_coulomb = readOr(jm, "frictionCoulomb", 0.0);
      cj.friction_viscous = readOr(jm, "frictionViscous", 0.0);
      if (!(cj.position_limits.min < cj.position_limits.max)) jm.require("limits").fail("expected positionLower < positionUpper");
      cj.position_limits.min = std::max(cj.position_limits.min, -2.0 * M_PI);
      cj.position_limits.max = std::min(cj.position_limits.max, 2.0 * M_PI);
      // Unlimited torque or speed: modsynth's checks need a number (no torque limit: 0).
      if (!std::isfinite(cj.peak_torque)) cj.peak_torque = 0.0;
      if (!std::isfinite(cj.max_speed)) cj.max_speed = 0.0;
      if (!std::isfinite(cj.max_acceleration)) cj.max_acceleration = 0.0;
      joints.push_back(j);
    }

  // The path from the in connector's body to the out connector's, joints parent to child.
  std::vector<int> path;
  std::string at = cin.body;
  std::set<std::string> seen{at};
  while (at != cout.body) {
    int next = -1;
    for (int k = 0; k < static_cast<int>(joints.size()); ++k)
      if (joints[k].parent == at && !seen.count(joints[k].child)) next = k;
    if (next < 0) {
      why = "no chain of joints leads from its body '" + cin.body + "' to '" + cout.body + "'";
      return std::nullopt;
    }
    path.push_back(next);
    at = joints[next].child;
    seen.insert(at);
  }
  if (seen.size() != bodies.size() || path.size() != joints.size()) {
    why = "it has bodies or joints off the path between its connectors (modsynth builds serial arms)";
    return std::nullopt;
  }
  for (const int k : path)
    if (joints[k].type != "revolute") {
      why = "joint of type '" + joints[k].type + "' (modsynth's joints are revolute)";
      return std::nullopt;
    }

  // Timor: two connectors meet turned by pi about x; a body hangs from its connector by
  // the inverse of the connector's pose; a joint turns about z of its frame.
  auto body = [&](const std::string& id) {
    const RawBody& b = bodies.at(id);
    ComposedStep s;
    s.kind = ComposedStep::Kind::Body;
    s.mass = b.mass;
    s.com = b.com;
    s.inertia = b.inertia;
    s.capsules = b.extent.capsules;
    if ((b.extent.hi.array() > b.extent.lo.array()).all()) {
      s.box_center = 0.5 * (b.extent.lo + b.extent.hi);
      s.box_size = b.extent.hi - b.extent.lo;
    }
    spec.steps.push_back(s);
    spec.mass += b.mass;
  };
  Eigen::Isometry3d flip = Eigen::Isometry3d::Identity();
  flip.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  pushFixed(spec.steps, flip * cin.pose.inverse());
  body(cin.body);
  double weakest = INFINITY;
  for (const int k : path) {
    pushFixed(spec.steps, joints[k].to_joint);
    ComposedStep s;
    s.kind = ComposedStep::Kind::Joint;
    s.joint = joints[k].joint;
    spec.steps.push_back(s);
    weakest = std::min(weakest, s.joint.torqueBudget());
    pushFixed(spec.steps, joints[k].to_child);
    body(joints[k].child);
  }
  pushFixed(spec.steps, cout.pose);
  spec.continuous_torque = spec.peak_torque = std::isfinite(weakest) ? weakest : 0.0;
  return spec;
}

}  // namespace

bool isModuleSet(const std::string& text) {
  try {
    const YAML::Node root = YAML::Load(text);
    if (!root.IsMap() || !root["modules"] || !root["modules"].IsSequence() || root["modules"].size() == 0) return false;
    const YAML::Node first = root["modules"][0];
    return first.IsMap() && first["header"];
  } catch (const YAML::Exception&) {
    return false;
  }
}

model::Catalog readModuleSet(const std::string& text, const std::string& file) {
  const YamlValue root = YamlValue::parse(text, file);
  const auto m = root.openMap();
  const fs::path folder = fs::path(file).parent_path();
  model::Catalog catalog;
  catalog.name = fs::absolute(fs::path(file)).parent_path().filename().string();
  catalog.description = "Timor module set " + file;
  catalog.module_set_file = file;
  for (const YamlValue& mv : m.require("modules").items()) {
    std::string why;
    auto spec = readModule(mv, folder, why);
    if (!spec) {
      catalog.left_out.push_back(mv.where() + ": module left out: " + why);
      continue;
    }
    if (catalog.find(spec->name)) mv.fail("module ID '" + spec->name + "' appears twice");
    catalog.modules.push_back(std::move(*spec));
  }
  if (catalog.modules.empty()) root.fail("no module modsynth can build");
  return catalog;
}

}  // namespace modsynth::task::detail
