#pragma once
// Evaluates the equation of state of every particle: pressure and sound speed from density
// and specific internal energy. A failed (spalled) particle carries no tension: its pressure
// is floored at 0 (material/tensile_failure.hpp).
#include "tessera/core/particles.hpp"
#include "tessera/material/material.hpp"

namespace tessera {

void update_equation_of_state(Particles& particles, const MaterialTable& materials);

// Spall: the particles whose stress fails their material's criterion fail, once and for all:
// their deviatoric stress goes to 0 and their pressure is floored at 0 (docs/method.md,
// "Spall").
void apply_tensile_failure(Particles& particles, const MaterialTable& materials);

}  // namespace tessera
