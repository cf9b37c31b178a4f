#include "tessera/io/atomic_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace tessera {

void write_text_atomically(const std::filesystem::path& path, const char* what,
                           const std::string& text) {
  write_atomically(path, what, [&](const std::filesystem::path& temporary) {
    std::FILE* file = std::fopen(temporary.c_str(), "wb");
    if (file == nullptr) throw std::runtime_error(std::strerror(errno));
    const bool written = std::fwrite(text.data(), 1, text.size(), file) == text.size();
    if (std::fclose(file) != 0 || !written) throw std::runtime_error(std::strerror(errno));
  });
}

}  // namespace tessera
