#pragma once
// A TOML deck (docs/decks.md) -> the Problem it describes, strictly validated: any unknown
// key, wrong type or out-of-range value is a tessera::InputError naming file, line and key.
#include <filesystem>
#include <string>
#include <vector>

#include "tessera/problem/problem.hpp"

namespace tessera {

// `overrides` are "key=value" strings (e.g. "run.cfl=0.3", "region[1].density=2.0"), set into
// the deck before validation. Particle pressure and sound speed are evaluated from the EOS.
Problem load_deck(const std::filesystem::path& deck,
                  const std::vector<std::string>& overrides = {});

}  // namespace tessera
