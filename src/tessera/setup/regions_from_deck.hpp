#pragma once
// The deck's [[region]] tables -> initial particles (positions, mass, density, energy,
// velocity, material), by the fill rule of setup/regions.hpp.
#include <vector>

#include "tessera/core/domain.hpp"
#include "tessera/core/particles.hpp"
#include "tessera/material/material.hpp"
#include "tessera/setup/deck_reader.hpp"

namespace tessera {

// Appends every region's particles; pressure and sound speed are left to the EOS update.
// Returns, per material, the mass its non-void regions give it: density x the area of each
// region's share of space (setup/regions.hpp, owned_area), 0 for a material with none.
std::vector<double> add_region_particles(TableReader& deck, const MaterialTable& materials,
                                         const Domain& domain, Particles& particles);

}  // namespace tessera
