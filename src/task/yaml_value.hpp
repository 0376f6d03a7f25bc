#pragma once
// Internal: a YAML node that knows its file and key path, so every check can fail with
// one line `file:line:col: key.path: what was expected`. yaml-cpp marks are 0-based.
#include <cstdint>
#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/yaml.h>

namespace modsynth::task::detail {

class YamlValue {
 public:
  YamlValue(YAML::Node node, std::string path, std::string file, YAML::Mark mark);
  /// The document root of `text`; a syntax error throws InputError.
  static YamlValue parse(const std::string& text, const std::string& file);

  [[noreturn]] void fail(const std::string& what) const;
  /// `file:line:col: key.path`, the prefix of every message about this value.
  std::string where() const;
  const std::string& path() const { return path_; }
  const std::string& file() const { return file_; }
  const YAML::Node& node() const { return node_; }

  double number() const;             ///< a finite number
  double nonNegative() const;        ///< a finite number >= 0
  double positive(double limit = 1e300) const;  ///< a finite number in (0, limit]
  double between(double lo, double hi) const;   ///< a finite number in [lo, hi]
  Eigen::Vector3d vec3Within(double limit) const;  ///< 3 numbers with |v_i| <= limit
  /// One number in (0, limit] for all three components, or 3 of them (a mesh's `scale`).
  Eigen::Vector3d positiveVec3OrNumber(double limit) const;
  long long integer() const;
  std::uint64_t unsignedInteger() const;  ///< 0 .. 2^64 - 1
  std::string string() const;        ///< a scalar without NUL characters
  bool boolean() const;              ///< true or false
  Eigen::Vector3d vec3() const;      ///< exactly 3 finite numbers
  std::vector<double> numbers() const;
  std::vector<YamlValue> items() const;  ///< a sequence, elements with path[i]

  /// A map whose keys must all be in `allowed`; duplicate keys are refused too.
  class Map;
  Map map(std::initializer_list<const char*> allowed) const;
  /// A map of any keys (another format's, whose keys this reader does not all use);
  /// duplicate keys are still refused.
  Map openMap() const;

 private:
  YAML::Node node_;
  std::string path_;
  std::string file_;
  YAML::Mark mark_;
};

class YamlValue::Map {
 public:
  Map(const YamlValue& self, std::initializer_list<const char*> allowed, bool open = false);
  bool has(const char* key) const;
  std::optional<YamlValue> get(const char* key) const;
  YamlValue require(const char* key) const;
  const YamlValue& self() const { return self_; }

 private:
  YamlValue child(const std::string& key, const YAML::Node& value, const YAML::Mark& key_mark) const;
  YamlValue self_;
};

/// A number as an error message shows it (6 significant digits).
std::string formatNumber(double v);

}  // namespace modsynth::task::detail
