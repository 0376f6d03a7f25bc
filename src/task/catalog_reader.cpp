#include "modsynth/task/catalog_reader.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <unordered_set>

#include "modsynth/math/rotation.hpp"
#include "modsynth/task/builtin_catalogs.hpp"
#include "modsynth/task/input_error.hpp"
#include "modsynth/task/limits.hpp"
#include "modsynth/task/text_file.hpp"
#include "joint_limits_key.hpp"
#include "module_set_reader.hpp"
#include "yaml_value.hpp"

namespace modsynth::task {

using detail::YamlValue;
using model::ModuleSpec;
using model::ModuleType;

namespace {

model::Range readRange(const YamlValue& v) {
  const auto m = v.map({"min", "max"});
  model::Range r{m.require("min").between(-CatalogLimits::twist, CatalogLimits::twist),
                 m.require("max").between(-CatalogLimits::twist, CatalogLimits::twist)};
  if (r.min > r.max) v.fail("min > max");
  return r;
}

Eigen::Matrix<double, 6, 1> readInertia(const YamlValue& v) {
  const auto values = v.numbers();
  if (values.size() != 6) v.fail("expected 6 numbers (ixx, iyy, izz, ixy, ixz, iyz), got " + std::to_string(values.size()));
  Eigen::Matrix<double, 6, 1> out;
  for (int i = 0; i < 6; ++i) out[i] = values[i];
  if ((out.head<3>().array() < 0.0).any()) v.fail("expected ixx, iyy, izz >= 0");
  if (out.cwiseAbs().maxCoeff() > CatalogLimits::inertia)
    v.fail("expected entries from -" + detail::formatNumber(CatalogLimits::inertia) + " to " +
           detail::formatNumber(CatalogLimits::inertia) + " kg m^2");
  return out;
}

// The solid drawn for a module: a box of `size` centred at `center` in its input frame.
void readBox(const YamlValue& v, ModuleSpec& s) {
  const auto m = v.map({"size", "center"});
  s.box_size = m.require("size").vec3Within(Limits::coordinate);
  if ((s.box_size.array() < 0.0).any()) m.require("size").fail("expected 3 numbers >= 0");
  s.box_center = m.has("center") ? m.require("center").vec3Within(Limits::coordinate)
                                 : Eigen::Vector3d(0.0, 0.0, 0.5 * s.box_size.z());
}

model::LinkInterface readInterface(const YamlValue& v) {
  const std::string s = v.string();
  if (s == "right-angle") return model::LinkInterface::RightAngle;
  if (s == "inline") return model::LinkInterface::Inline;
  v.fail("expected right-angle or inline, got '" + s + "'");
}

// An HRDF element type (X8-9, X5HeavyLeftInside, Custom): it becomes an XML attribute.
std::string readHrdfType(const YamlValue& v) {
  const std::string s = v.string();
  const bool plain = !s.empty() && s.size() <= 64 && s.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz"
                                                                          "0123456789-_.") == std::string::npos;
  if (!plain) v.fail("expected an HRDF type name: 1 to 64 letters, digits, '-', '_' or '.'");
  return s;
}

// The figures every module type shares, each within CatalogLimits.
double mass(const YamlValue& v) { return v.between(0.0, CatalogLimits::mass); }
double torque(const YamlValue& v) { return v.positive(CatalogLimits::torque); }
double length(const YamlValue& v) { return v.between(0.0, Limits::link_length); }
double speed(const YamlValue& v) { return v.between(CatalogLimits::min_speed, CatalogLimits::max_speed); }
double acceleration(const YamlValue& v) {
  return v.between(CatalogLimits::min_acceleration, CatalogLimits::max_acceleration);
}

ModuleSpec readModule(const YamlValue& v) {
  // Keys common to all types first; then the type decides what else is allowed.
  const auto probe = v.map({"name", "type", "note", "hrdf", "interfaces", "offset", "mass", "continuous_torque", "peak_torque",
                            "max_speed", "max_acceleration", "box", "com", "inertia",
                            "mass_base", "mass_per_length", "mass_length_offset", "edge_to_center", "tube_radius",
                            "input", "output", "twist", "xyz", "rpy_deg", "position_limits", "max_carried_mass"});
  ModuleSpec s;
  s.name = probe.require("name").string();
  if (auto h = probe.get("hrdf")) s.hrdf = readHrdfType(*h);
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
    s.offset = length(m.require("offset"));
    s.twist = readRange(m.require("twist"));
    if (auto x = m.get("peak_torque")) s.peak_torque = torque(*x);
    if (auto x = m.get("max_speed")) s.max_speed = speed(*x);
    if (auto x = m.get("max_acceleration")) s.max_acceleration = acceleration(*x);
    if (auto b = m.get("box")) readBox(*b, s);
    if (auto x = m.get("tube_radius")) s.tube_radius = length(*x);
    if (auto x = m.get("position_limits")) s.position_limits = detail::readJointLimits(*x);
  } else if (t == "actuator") {
    const auto m = v.map({"name", "type", "note", "hrdf", "interfaces", "offset", "mass", "continuous_torque",
                          "peak_torque", "max_speed", "max_acceleration", "box", "com", "inertia",
                          "position_limits", "max_carried_mass", "rotor_inertia"});
    s.type = ModuleType::Actuator;
    if (auto x = m.get("rotor_inertia")) s.rotor_inertia = x->between(0.0, CatalogLimits::inertia);
    s.offset = length(m.require("offset"));
    s.mass = mass(m.require("mass"));
    s.continuous_torque = torque(m.require("continuous_torque"));
    s.peak_torque = torque(m.require("peak_torque"));
    s.max_speed = speed(m.require("max_speed"));
    if (auto x = m.get("max_acceleration")) s.max_acceleration = acceleration(*x);
    if (auto b = m.get("box")) readBox(*b, s);
    if (auto c = m.get("com")) s.com = c->vec3Within(Limits::coordinate);
    if (auto i = m.get("inertia")) s.inertia = readInertia(*i);
    if (auto x = m.get("position_limits")) s.position_limits = detail::readJointLimits(*x);
  } else if (t == "link") {
    const auto m = v.map({"name", "type", "note", "hrdf", "interfaces", "mass_base", "mass_per_length", "mass_length_offset",
                          "edge_to_center", "tube_radius", "input", "output", "twist", "max_carried_mass"});
    s.type = ModuleType::Link;
    s.mass_base = mass(m.require("mass_base"));
    s.mass_per_length = mass(m.require("mass_per_length"));
    if (auto x = m.get("mass_length_offset")) s.mass_length_offset = length(*x);
    s.edge_to_center = length(m.require("edge_to_center"));
    if (auto x = m.get("tube_radius")) s.tube_radius = length(*x);
    if (auto x = m.get("input")) s.input = readInterface(*x);
    if (auto x = m.get("output")) s.output = readInterface(*x);
    s.twist = readRange(m.require("twist"));
  } else if (t == "bracket" || t == "end-effector") {
    const auto m =
        v.map({"name", "type", "note", "hrdf", "interfaces", "mass", "xyz", "rpy_deg", "com", "inertia", "box",
               "max_carried_mass"});
    s.type = t == "bracket" ? ModuleType::Bracket : ModuleType::EndEffector;
    s.mass = mass(m.require("mass"));
    s.xyz = m.require("xyz").vec3Within(Limits::link_length);
    if (auto r = m.get("rpy_deg")) s.rpy = r->vec3Within(CatalogLimits::angle_deg) * math::kDegToRad;
    s.com = m.has("com") ? m.require("com").vec3Within(Limits::coordinate) : Eigen::Vector3d(0.5 * s.xyz);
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
  if (modules.size() > static_cast<std::size_t>(CatalogLimits::modules))
    m.require("modules").fail(std::to_string(modules.size()) + " modules; at most " +
                              std::to_string(CatalogLimits::modules) + " are allowed");
  std::unordered_set<std::string> names;
  for (const auto& item : modules) {
    ModuleSpec s = readModule(item);
    if (!names.insert(s.name).second) item.fail("duplicate module name '" + s.name + "'");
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

model::Catalog loadNamedCatalog(const std::string& name, const std::string& dir, const std::string& where) {
  if (isBuiltinCatalog(name)) return loadBuiltinCatalog(name);
  const std::filesystem::path path = std::filesystem::path(dir) / name;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw InputError(where + ": unknown catalog '" + name + "'; expected dh, hebi-x, or the path of a catalog file or Timor module set (modules.json) (" +
                     path.string() + " does not exist)");
  return loadCatalogFile(path.string());
}

model::Catalog loadCatalogFile(const std::string& path) {
  const std::string text = readTextFile(path, "catalog file", FileLimits::catalog);
  return detail::isModuleSet(text) ? detail::readModuleSet(text, path) : readCatalog(text, path);
}

}  // namespace modsynth::task
