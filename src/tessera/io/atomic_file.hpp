#pragma once
// Every output is written to a temporary name and renamed over its path, so no reader ever
// sees a half-written file, and a failed write leaves nothing behind.
#include <exception>
#include <filesystem>
#include <string>
#include <system_error>

#include <fmt/format.h>

#include "tessera/core/error.hpp"

namespace tessera {

// Runs write(temporary) and renames the temporary over `path`; on any failure removes the
// temporary and throws InputError naming `what` and `path`.
template <class Write>
void write_atomically(const std::filesystem::path& path, const char* what, Write write) {
  const std::filesystem::path temporary = path.string() + ".tmp";
  try {
    write(temporary);
    std::filesystem::rename(temporary, path);
  } catch (const std::exception& e) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw InputError(fmt::format("cannot write {} '{}': {}", what, path.string(), e.what()));
  }
}

// Writes `text` as the whole file `path`, atomically as above.
void write_text_atomically(const std::filesystem::path& path, const char* what,
                           const std::string& text);

}  // namespace tessera
