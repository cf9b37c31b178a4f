#pragma once
// The deck's [[region]] tables -> initial particles (positions, mass, density, energy,
// velocity, material), by the fill rule of setup/regions.hpp.
#include "tessera/core/domain.hpp"
#include "tessera/core/particles.hpp"
#include "tessera/material/material.hpp"
#include "tessera/setup/deck_reader.hpp"

namespace tessera {

// Appends every region's particles; pressure and sound speed are left to the EOS update.
void add_region_particles(TableReader& deck, const MaterialTable& materials, const Domain& domain,
                          Particles& particles);

}  // namespace tessera
