#include "yaml_value.hpp"

#include <cmath>
#include <cstdint>
#include <set>
#include <sstream>

#include "modsynth/task/input_error.hpp"
#include "modsynth/task/whole_number.hpp"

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
  } catch (const YAML::DeepRecursion& e) {
    throw InputError(location(file, e.mark) + ": YAML nested more than " + std::to_string(e.depth() - 1) +
                     " levels deep");
  } catch (const YAML::Exception& e) {
    throw InputError(location(file, e.mark) + ": YAML syntax error: " + e.msg);
  }
}

std::string YamlValue::where() const {
  return location(file_, mark_) + ": " + (path_.empty() ? std::string("(document)") : path_);
}

void YamlValue::fail(const std::string& what) const { throw InputError(where() + ": " + what); }

namespace {

// A number must be written as one: a plain scalar ('1' and !!str 1 are strings) or one
// explicitly tagged as a number.
bool plainOrNumberTag(const YAML::Node& n) {
  const std::string& tag = n.Tag();
  return tag == "?" || tag == "tag:yaml.org,2002:int" || tag == "tag:yaml.org,2002:float";
}

}  // namespace

std::string formatNumber(double v) {
  std::ostringstream ss;
  ss << v;
  return ss.str();
}

double YamlValue::number() const {
  if (!node_.IsScalar()) fail(std::string("expected a number, got ") + kindOf(node_));
  if (!plainOrNumberTag(node_)) fail("expected a number, got the string '" + node_.Scalar() + "'");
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

double YamlValue::positive(double limit) const {
  const double v = number();
  if (v <= 0.0) fail("expected a number > 0, got " + node_.Scalar());
  if (v > limit) fail("expected a number > 0 and <= " + formatNumber(limit) + ", got " + node_.Scalar());
  return v;
}

double YamlValue::between(double lo, double hi) const {
  const double v = number();
  if (v < lo || v > hi) fail("expected a number from " + formatNumber(lo) + " to " + formatNumber(hi) + ", got " + node_.Scalar());
  return v;
}

Eigen::Vector3d YamlValue::vec3Within(double limit) const {
  const Eigen::Vector3d v = vec3();
  if (v.cwiseAbs().maxCoeff() > limit)
    fail("expected 3 numbers from " + formatNumber(-limit) + " to " + formatNumber(limit));
  return v;
}

Eigen::Vector3d YamlValue::positiveVec3OrNumber(double limit) const {
  if (!node_.IsSequence()) return Eigen::Vector3d::Constant(positive(limit));
  const Eigen::Vector3d v = vec3Within(limit);
  if ((v.array() <= 0.0).any()) fail("expected a number > 0 or 3 numbers > 0");
  return v;
}

long long YamlValue::integer() const {
  if (!node_.IsScalar()) fail(std::string("expected an integer, got ") + kindOf(node_));
  if (!plainOrNumberTag(node_)) fail("expected an integer, got the string '" + node_.Scalar() + "'");
  try {
    return node_.as<long long>();
  } catch (const YAML::Exception&) {
    fail("expected an integer, got '" + node_.Scalar() + "'");
  }
}

std::uint64_t YamlValue::unsignedInteger() const {
  if (!node_.IsScalar()) fail(std::string("expected an integer, got ") + kindOf(node_));
  const std::optional<std::uint64_t> v = plainOrNumberTag(node_) ? parseUnsigned64(node_.Scalar()) : std::nullopt;
  if (!v) fail("expected an integer from 0 to 18446744073709551615, got '" + node_.Scalar() + "'");
  return *v;
}

namespace {

// Well-formed UTF-8 (RFC 3629: no overlong forms, no surrogates, at most U+10FFFF), so
// that every output format (JSON above all) can carry the string.
bool validUtf8(const std::string& s) {
  const auto* p = reinterpret_cast<const unsigned char*>(s.data());
  const auto* const end = p + s.size();
  while (p < end) {
    const unsigned c = *p;
    int extra = 0;
    unsigned lo = 0x80, hi = 0xBF;  // the range of the first continuation byte
    if (c < 0x80) extra = 0;
    else if (c >= 0xC2 && c <= 0xDF) extra = 1;
    else if (c == 0xE0) extra = 2, lo = 0xA0;
    else if (c == 0xED) extra = 2, hi = 0x9F;
    else if (c >= 0xE1 && c <= 0xEF) extra = 2;
    else if (c == 0xF0) extra = 3, lo = 0x90;
    else if (c >= 0xF1 && c <= 0xF3) extra = 3;
    else if (c == 0xF4) extra = 3, hi = 0x8F;
    else return false;
    if (end - p <= extra) return extra == 0;
    for (int k = 1; k <= extra; ++k) {
      const unsigned b = p[k];
      if (b < (k == 1 ? lo : 0x80) || b > (k == 1 ? hi : 0xBF)) return false;
    }
    p += 1 + extra;
  }
  return true;
}

}  // namespace

std::string YamlValue::string() const {
  if (!node_.IsScalar()) fail(std::string("expected a string, got ") + kindOf(node_));
  if (node_.Scalar().find('\0') != std::string::npos) fail("expected a string without NUL characters");
  if (!validUtf8(node_.Scalar())) fail("expected a string of valid UTF-8 text");
  return node_.Scalar();
}

bool YamlValue::boolean() const {
  const std::string s = node_.IsScalar() ? node_.Scalar() : "";
  if (s == "true") return true;
  if (s == "false") return false;
  fail("expected true or false, got " + (node_.IsScalar() ? "'" + s + "'" : std::string(kindOf(node_))));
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
YamlValue::Map YamlValue::openMap() const { return Map(*this, {}, true); }

YamlValue::Map::Map(const YamlValue& self, std::initializer_list<const char*> allowed, bool open) : self_(self) {
  std::string expected;
  for (const char* a : allowed) expected += (expected.empty() ? "" : ", ") + std::string(a);
  // A scalar where a map belongs (`tolerance: 0.005`) is told which keys the map takes.
  if (!self.node_.IsMap())
    self.fail(std::string("expected a map") + (expected.empty() ? "" : " of " + expected) + ", got " +
              kindOf(self.node_));
  std::set<std::string> seen;
  for (auto it = self.node_.begin(); it != self.node_.end(); ++it) {
    const YamlValue key(it->first, self.path_, self.file_, self.mark_);
    const std::string name = key.string();
    const std::string key_path = self.path_.empty() ? name : self.path_ + "." + name;
    const YamlValue at_key(it->first, key_path, self.file_, self.mark_);
    bool known = false;
    for (const char* a : allowed) known = known || name == a;
    if (!known && !open) at_key.fail("unknown key; expected one of: " + expected);
    if (!seen.insert(name).second) at_key.fail("duplicate key");
  }
}

YamlValue YamlValue::Map::child(const std::string& key, const YAML::Node& value, const YAML::Mark& key_mark) const {
  YamlValue v(value, self_.path_.empty() ? key : self_.path_ + "." + key, self_.file_, self_.mark_);
  // An empty value has no place of its own (yaml-cpp marks the next token, often on the
  // next line): name the key's.
  if (value.IsNull() && key_mark.line >= 0) v.mark_ = key_mark;
  return v;
}

bool YamlValue::Map::has(const char* key) const { return static_cast<bool>(self_.node_[key]); }

std::optional<YamlValue> YamlValue::Map::get(const char* key) const {
  for (auto it = self_.node_.begin(); it != self_.node_.end(); ++it)
    if (it->first.IsScalar() && it->first.Scalar() == key) return child(key, it->second, it->first.Mark());
  return std::nullopt;
}

YamlValue YamlValue::Map::require(const char* key) const {
  auto v = get(key);
  if (!v) self_.fail(std::string("missing required key '") + key + "'");
  return *v;
}

}  // namespace modsynth::task::detail
