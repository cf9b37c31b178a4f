#pragma once
// Where Tessera's data (the materials library, data/ of the source tree) is found: the
// directory named by the environment variable TESSERA_DATA when it is set; else, relative to
// the running binary, ../share/tessera (an install: <prefix>/bin/tessera beside
// <prefix>/share/tessera) or data/ (the build tree, where CMake links build/data to the
// source's data/), the first that exists.
#include <filesystem>

namespace tessera {

// When no candidate exists, the install location, so that an error names where it looked.
std::filesystem::path data_directory();

}  // namespace tessera
