#pragma once
// Evaluates the equation of state of every particle: pressure and sound speed from density
// and specific internal energy.
#include "tessera/core/particles.hpp"
#include "tessera/material/material.hpp"

namespace tessera {

void update_equation_of_state(Particles& particles, const MaterialTable& materials);

}  // namespace tessera
