#pragma once
// The deck's [[inflow]] tables -> the inflow apertures of the run (solver/inflow_spec.hpp,
// paper section 4.4).
#include <vector>

#include "tessera/core/domain.hpp"
#include "tessera/material/material.hpp"
#include "tessera/setup/deck_reader.hpp"
#include "tessera/solver/inflow_spec.hpp"

namespace tessera {

// None when the deck has no [[inflow]].
std::vector<InflowSpec> read_inflows(TableReader& deck, const MaterialTable& materials,
                                     const Domain& domain);

}  // namespace tessera
