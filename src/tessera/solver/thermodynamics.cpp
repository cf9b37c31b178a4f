#include "tessera/solver/thermodynamics.hpp"

#include <algorithm>
#include <cmath>

namespace tessera {

void update_equation_of_state(Particles& particles, const MaterialTable& materials) {
  const auto n = static_cast<long>(particles.size());
#pragma omp parallel for schedule(guided)
  for (long i = 0; i < n; ++i) {
    const EquationOfState& eos = *materials[particles.material[i]].eos;
    const double rho = particles.density[i];
    const double e = particles.internal_energy[i];
    const double p = eos.pressure(rho, e);
    particles.pressure[i] = particles.failed[i] ? std::max(p, 0.0) : p;
    particles.sound_speed[i] = std::sqrt(eos.sound_speed_squared(rho, e));
  }
}

void apply_tensile_failure(Particles& particles, const MaterialTable& materials) {
  const auto n = static_cast<long>(particles.size());
#pragma omp parallel for schedule(guided)
  for (long i = 0; i < n; ++i) {
    const Material& material = materials[particles.material[i]];
    if (particles.failed[i] || particles.is_void[i] || !material.failure) continue;
    if (!material.failure->fails(particles.pressure[i], particles.deviatoric_xx[i],
                                 particles.deviatoric_yy[i], particles.deviatoric_xy[i]))
      continue;
    // The energy stays in the particle: the elastic shear energy is part of its internal
    // energy, so total energy is unchanged.
    particles.failed[i] = 1;
    particles.deviatoric_xx[i] = particles.deviatoric_yy[i] = particles.deviatoric_xy[i] = 0.0;
    particles.pressure[i] = std::max(particles.pressure[i], 0.0);
  }
}

}  // namespace tessera
