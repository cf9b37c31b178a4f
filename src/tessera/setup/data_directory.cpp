#include "tessera/setup/data_directory.hpp"

#include <cstdlib>
#include <system_error>

namespace tessera {

namespace {

namespace fs = std::filesystem;

// The directory holding the running executable ("" when the system does not say).
fs::path binary_directory() {
  std::error_code ec;
  const fs::path executable = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : executable.parent_path();
}

}  // namespace

fs::path data_directory() {
  const char* variable = std::getenv("TESSERA_DATA");
  if (variable != nullptr && *variable != '\0') return variable;
  const fs::path binary = binary_directory();
  const fs::path installed = (binary / TESSERA_DATA_FROM_BINARY).lexically_normal();
  const fs::path build_tree = binary / "data";
  std::error_code ec;
  if (!fs::is_directory(installed, ec) && fs::is_directory(build_tree, ec)) return build_tree;
  return installed;
}

}  // namespace tessera
