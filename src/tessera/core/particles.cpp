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
  x.push_back(px);
  y.push_back(py);
  u.push_back(pu);
  v.push_back(pv);
  mass.push_back(pmass);
  density.push_back(pdensity);
  internal_energy.push_back(pinternal_energy);
  pressure.push_back(0.0);
  sound_speed.push_back(0.0);
  deviatoric_xx.push_back(0.0);
  deviatoric_yy.push_back(0.0);
  deviatoric_xy.push_back(0.0);
  plastic_strain.push_back(0.0);
  material.push_back(pmaterial);
  is_void.push_back(pvoid ? 1 : 0);
}

}  // namespace tessera
