#include "modsynth/task/catalog_reader.hpp"

#include <cmath>

#include "modsynth/math/rotation.hpp"
#include "modsynth/task/builtin_catalogs.hpp"
#include "modsynth/task/input_error.hpp"
#include "modsynth/task/limits.hpp"
#include "modsynth/task/text_file.hpp"
#include "joint_limits_key.hpp"
#include "yaml_value.hpp"

namespace modsynth::task {

using detail::YamlValue;
using model::ModuleSpec;
using model::ModuleType;

namespace {

model::Range readRange(const YamlValue& v) {
  const auto m = v.map({"min", "max"});
  model::Range r{m.require("min").number(), m.require("max").number()};
  if (r.min > r.max) v.fail("min > max");
  return r;
}

Eigen::Matrix<double, 6, 1> readInertia(const YamlValue& v) {
  const auto values = v.numbers();
  if (values.size() != 6) v.fail("expected 6 numbers (ixx, iyy, izz, ixy, ixz, iyz), got " + std::to_string(values.size()));
  Eigen::Matrix<double, 6, 1> out;
  for (int i = 0; i < 6; ++i) out[i] = values[i];
  if ((out.head<3>().array() < 0.0).any()) v.fail("expected ixx, iyy, izz >= 0");
  return out;
}

// The solid drawn for a module: a box of `size` centred at `center` in its input frame.
void readBox(const YamlValue& v, ModuleSpec& s) {
  const auto m = v.map({"size", "center"});
  s.box_size = m.require("size").vec3();
  if ((s.box_size.array() < 0.0).any()) m.require("size").fail("expected 3 numbers >= 0");
  s.box_center = m.has("center") ? m.require("center").vec3() : Eigen::Vector3d(0.0, 0.0, 0.5 * s.box_size.z());
}

model::LinkInterface readInterface(const YamlValue& v) {
  const std::string s = v.string();
  if (s == "right-angle") return model::LinkInterface::RightAngle;
  if (s == "inline") return model::LinkInterface::Inline;
  v.fail("expected right-angle or inline, got '" + s + "'");
}

ModuleSpec readModule(const YamlValue& v) {
  // Keys common to all types first; then the type decides what else is allowed.
  const auto probe = v.map({"name", "type", "note", "hrdf", "interfaces", "offset", "mass", "continuous_torque", "peak_torque",
                            "max_speed", "max_acceleration", "box", "com", "inertia",
                            "mass_base", "mass_per_length", "mass_length_offset", "edge_to_center", "tube_radius",
                            "input", "output", "twist", "xyz", "rpy_deg", "position_limits", "max_carried_mass"});
  ModuleSpec s;
  s.name = probe.require("name").string();
  if (auto h = probe.get("hrdf")) s.hrdf = h->string();
  if (auto i = probe.get("interfaces")) {
    if (probe.require("type").string() == "dh-module") i->fail("dh modules have no interfaces");
    const auto m = i->map({"input", "output"});
    s.interface_in = m.require("input").string();
    s.interface_out = m.require("output").string();
  }
  const YamlValue type = probe.require("type");
  const std::string t = type.string();
  if (t == "dh-module") {
    const auto m = v.map({"name", "type", "note", "offset", "twist", "peak_torque", "max_speed", "max_acceleration",
                          "box", "tube_radius", "position_limits"});
    s.type = ModuleType::DhModule;
    s.offset = m.require("offset").nonNegative();
    s.twist = readRange(m.require("twist"));
    if (auto x = m.get("peak_torque")) s.peak_torque = x->positive();
    if (auto x = m.get("max_speed")) s.max_speed = x->positive();
    if (auto x = m.get("max_acceleration")) s.max_acceleration = x->positive();
    if (auto b = m.get("box")) readBox(*b, s);
    if (auto x = m.get("tube_radius")) s.tube_radius = x->nonNegative();
    if (auto x = m.get("position_limits")) s.position_limits = detail::readJointLimits(*x);
  } else if (t == "actuator") {
    const auto m = v.map({"name", "type", "note", "hrdf", "interfaces", "offset", "mass", "continuous_torque",
                          "peak_torque", "max_speed", "max_acceleration", "box", "com", "inertia",
                          "position_limits", "max_carried_mass", "rotor_inertia"});
    s.type = ModuleType::Actuator;
    if (auto x = m.get("rotor_inertia")) s.rotor_inertia = x->nonNegative();
    s.offset = m.require("offset").nonNegative();
    s.mass = m.require("mass").nonNegative();
    s.continuous_torque = m.require("continuous_torque").positive();
    s.peak_torque = m.require("peak_torque").positive();
    s.max_speed = m.require("max_speed").positive();
    if (auto x = m.get("max_acceleration")) s.max_acceleration = x->positive();
    if (auto b = m.get("box")) readBox(*b, s);
    if (auto c = m.get("com")) s.com = c->vec3();
    if (auto i = m.get("inertia")) s.inertia = readInertia(*i);
    if (auto x = m.get("position_limits")) s.position_limits = detail::readJointLimits(*x);
  } else if (t == "link") {
    const auto m = v.map({"name", "type", "note", "hrdf", "interfaces", "mass_base", "mass_per_length", "mass_length_offset",
                          "edge_to_center", "tube_radius", "input", "output", "twist", "max_carried_mass"});
    s.type = ModuleType::Link;
    s.mass_base = m.require("mass_base").nonNegative();
    s.mass_per_length = m.require("mass_per_length").nonNegative();
    if (auto x = m.get("mass_length_offset")) s.mass_length_offset = x->nonNegative();
    s.edge_to_center = m.require("edge_to_center").nonNegative();
    if (auto x = m.get("tube_radius")) s.tube_radius = x->nonNegative();
    if (auto x = m.get("input")) s.input = readInterface(*x);
    if (auto x = m.get("output")) s.output = readInterface(*x);
    s.twist = readRange(m.require("twist"));
  } else if (t == "bracket" || t == "end-effector") {
    const auto m =
        v.map({"name", "type", "note", "hrdf", "interfaces", "mass", "xyz", "rpy_deg", "com", "inertia", "box",
               "max_carried_mass"});
    s.type = t == "bracket" ? ModuleType::Bracket : ModuleType::EndEffector;
    s.mass = m.require("mass").nonNegative();
    s.xyz = m.require("xyz").vec3();
    if (auto r = m.get("rpy_deg")) s.rpy = r->vec3() * math::kDegToRad;
    s.com = m.has("com") ? m.require("com").vec3() : Eigen::Vector3d(0.5 * s.xyz);
    if (auto i = m.get("inertia")) s.inertia = readInertia(*i);
    if (auto b = m.get("box")) readBox(*b, s);
  } else {
    type.fail("unknown module type '" + t + "'; expected dh-module, actuator, link, bracket or end-effector");
  }
  // Read after the type's own keys: a dh module (massless) has no such key.
  if (auto x = probe.get("max_carried_mass")) s.max_carried_mass = x->between(0.0, Limits::carried_mass);
  return s;
}

}  // namespace

model::Catalog readCatalog(const std::string& yaml_text, const std::string& file) {
  const YamlValue root = YamlValue::parse(yaml_text, file);
  const auto m = root.map({"format", "name", "description", "sources", "modules"});
  const YamlValue format = m.require("format");
  if (format.integer() != 1) format.fail("unsupported catalog format " + format.string() + ", expected 1");
  model::Catalog c;
  c.name = m.require("name").string();
  if (auto d = m.get("description")) c.description = d->string();
  const auto modules = m.require("modules").items();
  if (modules.empty()) m.require("modules").fail("expected at least one module");
  for (const auto& item : modules) {
    ModuleSpec s = readModule(item);
    if (c.find(s.name) != nullptr) item.fail("duplicate module name '" + s.name + "'");
    c.modules.push_back(std::move(s));
  }
  return c;
}

bool isBuiltinCatalog(const std::string& name) {
  for (const auto& b : builtinCatalogs())
    if (name == b.name) return true;
  return false;
}

model::Catalog loadBuiltinCatalog(const std::string& name) {
  for (const auto& b : builtinCatalogs())
    if (name == b.name) return readCatalog(b.yaml, std::string("<built-in catalog ") + b.name + ">");
  throw InputError("unknown built-in catalog '" + name + "'");
}

model::Catalog loadCatalogFile(const std::string& path) { return readCatalog(readTextFile(path, "file"), path); }

}  // namespace modsynth::task
