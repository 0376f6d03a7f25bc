#pragma once
// Internal: a YAML node that knows its file and key path, so every check can fail with
// one line `file:line:col: key.path: what was expected`. yaml-cpp marks are 0-based.
#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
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
  double positive() const;           ///< a finite number > 0
  long long integer() const;
  std::string string() const;
  Eigen::Vector3d vec3() const;      ///< exactly 3 finite numbers
  std::vector<double> numbers() const;
  std::vector<YamlValue> items() const;  ///< a sequence, elements with path[i]

  /// A map whose keys must all be in `allowed`; duplicate keys are refused too.
  class Map;
  Map map(std::initializer_list<const char*> allowed) const;

 private:
  YAML::Node node_;
  std::string path_;
  std::string file_;
  YAML::Mark mark_;
};

class YamlValue::Map {
 public:
  Map(const YamlValue& self, std::initializer_list<const char*> allowed);
  bool has(const char* key) const;
  std::optional<YamlValue> get(const char* key) const;
  YamlValue require(const char* key) const;
  const YamlValue& self() const { return self_; }

 private:
  YamlValue child(const std::string& key, const YAML::Node& value) const;
  YamlValue self_;
};

}  // namespace modsynth::task::detail
