#pragma once
#include <string>

#include "modsynth/model/catalog.hpp"

namespace modsynth::task {

/// Reads a catalog from YAML text; `file` names it in error messages.
/// Throws InputError.
model::Catalog readCatalog(const std::string& yaml_text, const std::string& file);

/// A built-in catalog by name (dh, hebi-x), or a catalog file. Throws InputError.
model::Catalog loadBuiltinCatalog(const std::string& name);
model::Catalog loadCatalogFile(const std::string& path);
bool isBuiltinCatalog(const std::string& name);
/// The catalog `name` names: a built-in catalog, else the catalog file `dir/name`.
/// Neither: InputError `WHERE: unknown catalog ...` (`where`: the key or flag that named it).
model::Catalog loadNamedCatalog(const std::string& name, const std::string& dir, const std::string& where);

}  // namespace modsynth::task
