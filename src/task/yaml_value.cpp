#include "yaml_value.hpp"

#include <cmath>
#include <set>

#include "modsynth/task/input_error.hpp"

namespace modsynth::task::detail {
namespace {

std::string location(const std::string& file, const YAML::Mark& mark) {
  if (mark.line < 0) return file;
  return file + ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
}

const char* kindOf(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Null: return "nothing";
    case YAML::NodeType::Scalar: return "a scalar";
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Map: return "a map";
    default: return "nothing";
  }
}

}  // namespace

YamlValue::YamlValue(YAML::Node node, std::string path, std::string file, YAML::Mark mark)
    : node_(std::move(node)), path_(std::move(path)), file_(std::move(file)), mark_(mark) {
  if (node_.IsDefined() && node_.Mark().line >= 0) mark_ = node_.Mark();
}

YamlValue YamlValue::parse(const std::string& text, const std::string& file) {
  try {
    YAML::Node root = YAML::Load(text);
    YAML::Mark start;
    start.line = 0;
    start.column = 0;
    return YamlValue(root, "", file, start);
  } catch (const YAML::Exception& e) {
    throw InputError(location(file, e.mark) + ": YAML syntax error: " + e.msg);
  }
}

std::string YamlValue::where() const {
  return location(file_, mark_) + ": " + (path_.empty() ? std::string("(document)") : path_);
}

void YamlValue::fail(const std::string& what) const { throw InputError(where() + ": " + what); }

double YamlValue::number() const {
  if (!node_.IsScalar()) fail(std::string("expected a number, got ") + kindOf(node_));
  double v = 0.0;
  try {
    v = node_.as<double>();
  } catch (const YAML::Exception&) {
    fail("expected a number, got '" + node_.Scalar() + "'");
  }
  if (!std::isfinite(v)) fail("expected a finite number, got '" + node_.Scalar() + "'");
  return v;
}

double YamlValue::nonNegative() const {
  const double v = number();
  if (v < 0.0) fail("expected a number >= 0, got " + node_.Scalar());
  return v;
}

double YamlValue::positive() const {
  const double v = number();
  if (v <= 0.0) fail("expected a number > 0, got " + node_.Scalar());
  return v;
}

long long YamlValue::integer() const {
  if (!node_.IsScalar()) fail(std::string("expected an integer, got ") + kindOf(node_));
  try {
    return node_.as<long long>();
  } catch (const YAML::Exception&) {
    fail("expected an integer, got '" + node_.Scalar() + "'");
  }
}

std::string YamlValue::string() const {
  if (!node_.IsScalar()) fail(std::string("expected a string, got ") + kindOf(node_));
  return node_.Scalar();
}

std::vector<YamlValue> YamlValue::items() const {
  if (!node_.IsSequence()) fail(std::string("expected a list, got ") + kindOf(node_));
  std::vector<YamlValue> out;
  for (std::size_t i = 0; i < node_.size(); ++i)
    out.emplace_back(node_[i], path_ + "[" + std::to_string(i) + "]", file_, mark_);
  return out;
}

std::vector<double> YamlValue::numbers() const {
  std::vector<double> out;
  for (const auto& item : items()) out.push_back(item.number());
  return out;
}

Eigen::Vector3d YamlValue::vec3() const {
  if (!node_.IsSequence()) fail(std::string("expected 3 numbers, got ") + kindOf(node_));
  if (node_.size() != 3) fail("expected 3 numbers, got " + std::to_string(node_.size()));
  const auto v = numbers();
  return {v[0], v[1], v[2]};
}

YamlValue::Map YamlValue::map(std::initializer_list<const char*> allowed) const { return Map(*this, allowed); }

YamlValue::Map::Map(const YamlValue& self, std::initializer_list<const char*> allowed) : self_(self) {
  if (!self.node_.IsMap()) self.fail(std::string("expected a map, got ") + kindOf(self.node_));
  std::set<std::string> seen;
  for (auto it = self.node_.begin(); it != self.node_.end(); ++it) {
    const YamlValue key(it->first, self.path_, self.file_, self.mark_);
    const std::string name = key.string();
    const std::string key_path = self.path_.empty() ? name : self.path_ + "." + name;
    const YamlValue at_key(it->first, key_path, self.file_, self.mark_);
    bool known = false;
    std::string expected;
    for (const char* a : allowed) {
      known = known || name == a;
      expected += (expected.empty() ? "" : ", ") + std::string(a);
    }
    if (!known) at_key.fail("unknown key; expected one of: " + expected);
    if (!seen.insert(name).second) at_key.fail("duplicate key");
  }
}

YamlValue YamlValue::Map::child(const std::string& key, const YAML::Node& value) const {
  return YamlValue(value, self_.path_.empty() ? key : self_.path_ + "." + key, self_.file_, self_.mark_);
}

bool YamlValue::Map::has(const char* key) const { return static_cast<bool>(self_.node_[key]); }

std::optional<YamlValue> YamlValue::Map::get(const char* key) const {
  const YAML::Node value = self_.node_[key];
  if (!value) return std::nullopt;
  return child(key, value);
}

YamlValue YamlValue::Map::require(const char* key) const {
  auto v = get(key);
  if (!v) self_.fail(std::string("missing required key '") + key + "'");
  return *v;
}

}  // namespace modsynth::task::detail
