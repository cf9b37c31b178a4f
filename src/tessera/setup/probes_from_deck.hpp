#pragma once
// The deck's [[probe]] tables -> the Lagrangian probes a run records (io/probes.hpp).
#include <memory>
#include <vector>

#include <toml++/toml.h>

#include "tessera/core/domain.hpp"
#include "tessera/problem/output_control.hpp"
#include "tessera/setup/deck_reader.hpp"

namespace tessera {

// `deck` reads `document`, the deck's root table; none when the deck has no [[probe]].
std::vector<ProbeSpec> read_probes(TableReader& deck, const toml::table& document,
                                   std::shared_ptr<const DeckSource> source,
                                   const Domain& domain);

}  // namespace tessera
