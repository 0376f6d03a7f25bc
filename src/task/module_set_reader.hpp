#pragma once
// Internal: a Timor module set (`modules.json` of timor-python 1.1.1; docs/COBRA.md)
// read into a catalog of composed modules. JSON is YAML, so errors name line and key.
#include <string>

#include "modsynth/model/catalog.hpp"

namespace modsynth::task::detail {

/// Whether `text` looks like a module set: a map with a `modules` list of maps with a
/// `header` (a modsynth catalog has `modules` too, without headers).
bool isModuleSet(const std::string& text);

/// The catalog of the module set in `text`, read from `file` (its folder holds the
/// meshes). Its name is the file's folder name (Timor names its sets so: IMPROV).
/// Modules modsynth cannot build into a serial arm (a prismatic joint, more or fewer
/// than two connectors, a body off the path between them) are left out, one line each
/// in the catalog's `left_out`. Throws InputError.
model::Catalog readModuleSet(const std::string& text, const std::string& file);

}  // namespace modsynth::task::detail
