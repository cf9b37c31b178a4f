#pragma once
// The materials library (data/materials.toml): named materials a deck uses by
// `library = "<name>"` inside a [[material]] table: materials.toml in the data directory
// (setup/data_directory.hpp).
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "tessera/setup/deck_reader.hpp"

namespace tessera {

struct MaterialLibrary {
  std::filesystem::path path;
  toml::table entries;  // one table per material, keyed by its library name
  std::shared_ptr<const DeckSource> source;

  std::vector<std::string> names() const;  // in the file's order
  const toml::table* entry(std::string_view name) const;
};

std::filesystem::path material_library_path();

// Parses the library; a missing file or a TOML syntax error is an InputError naming the file.
MaterialLibrary load_material_library(const std::filesystem::path& path);

}  // namespace tessera
