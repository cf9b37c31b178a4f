// Fuzz target for the deck reader (setup/deck.hpp): any bytes, read as a deck, either load or
// end in one tessera::InputError (a message naming what is wrong); anything else (another
// exception, a crash, a sanitizer report, a hang) is a bug. Built two ways (CMakeLists.txt):
// with libFuzzer under clang (TESSERA_FUZZ=ON) to search, and with tests/fuzz/replay_main.cpp
// to replay the kept corpus (tests/fuzz/corpus) in every test run.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include "tessera/core/error.hpp"
#include "tessera/setup/deck.hpp"

namespace {

// The deck reader takes a path: one scratch file per process.
const std::filesystem::path& scratch_deck() {
  static const std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("tessera_fuzz_deck_" + std::to_string(getpid()) + ".toml");
  return path;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  {
    std::ofstream deck(scratch_deck(), std::ios::binary | std::ios::trunc);
    deck.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    tessera::load_deck(scratch_deck());
  } catch (const tessera::InputError&) {
    // The expected end of a bad deck.
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz_deck: not an InputError: %s\n", e.what());
    std::abort();
  }
  return 0;
}
