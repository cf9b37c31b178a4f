#include "tessera/setup/material_library.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "tessera/core/error.hpp"
#include "tessera/setup/data_directory.hpp"

namespace tessera {

std::vector<std::string> MaterialLibrary::names() const {
  std::vector<std::string> ordered;
  for (const auto& [name, node] : entries) ordered.emplace_back(name.str());
  std::sort(ordered.begin(), ordered.end(), [&](const std::string& a, const std::string& b) {
    return entries.get(a)->source().begin.line < entries.get(b)->source().begin.line;
  });
  return ordered;
}

const toml::table* MaterialLibrary::entry(std::string_view name) const {
  return entries.get_as<toml::table>(name);
}

std::filesystem::path material_library_path() { return data_directory() / "materials.toml"; }

MaterialLibrary load_material_library(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw InputError(fmt::format("{}: cannot open the materials library: {} (set TESSERA_DATA to "
                                 "the directory holding materials.toml)",
                                 path.string(), std::strerror(errno)));
  std::ostringstream text;
  text << in.rdbuf();
  MaterialLibrary library;
  library.path = path;
  auto source = std::make_shared<DeckSource>();
  source->path = path.string();
  library.source = std::move(source);
  try {
    library.entries = toml::parse(text.str(), path.string());
  } catch (const toml::parse_error& error) {
    throw InputError(fmt::format("{}:{}:{}: TOML syntax error: {}", path.string(),
                                 error.source().begin.line, error.source().begin.column,
                                 error.description()));
  }
  for (const auto& [name, node] : library.entries)
    if (!node.is_table())
      throw InputError(fmt::format("{}:{}:{}: '{}' must be a table [{}] describing one material",
                                   path.string(), node.source().begin.line,
                                   node.source().begin.column, name.str(), name.str()));
  return library;
}

}  // namespace tessera
