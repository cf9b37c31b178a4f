#include "tessera/core/particles.hpp"

namespace tessera {

void Particles::resize(std::size_t n) {
  for (const ParticleArray& field : kParticleArrays) (this->*field.member).resize(n, 0.0);
  material.resize(n, 0);
  is_void.resize(n, 0);
}

void Particles::move_particle(std::size_t from, std::size_t to) {
  for (const ParticleArray& field : kParticleArrays) {
    std::vector<double>& values = this->*field.member;
    values[to] = values[from];
  }
  material[to] = material[from];
  is_void[to] = is_void[from];
}

void Particles::add(double px, double py, double pu, double pv, double pmass, double pdensity,
                    double pinternal_energy, int pmaterial, bool pvoid) {
  const std::size_t i = size();
  resize(i + 1);  // every array, the new entries 0
  x[i] = px;
  y[i] = py;
  u[i] = pu;
  v[i] = pv;
  mass[i] = pmass;
  density[i] = pdensity;
  internal_energy[i] = pinternal_energy;
  material[i] = pmaterial;
  is_void[i] = pvoid ? 1 : 0;
}

}  // namespace tessera
