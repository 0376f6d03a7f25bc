#pragma once
#include <string>
#include <vector>

namespace modsynth::task {

/// A catalog compiled into the library from data/catalogs/NAME.yaml.
struct BuiltinCatalog {
  const char* name;
  const char* yaml;
};

const std::vector<BuiltinCatalog>& builtinCatalogs();

}  // namespace modsynth::task
