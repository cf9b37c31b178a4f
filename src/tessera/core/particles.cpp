#include "tessera/core/particles.hpp"

namespace tessera {

void Particles::resize(std::size_t n) {
  const std::size_t before = size();
  for_each_particle_array(*this, [n](const char*, auto& values) { values.resize(n, 0); });
  for (std::size_t i = before; i < n; ++i) id[i] = next_id++;
}

void Particles::move_particle(std::size_t from, std::size_t to) {
  for_each_particle_array(*this, [=](const char*, auto& values) { values[to] = values[from]; });
}

std::size_t Particles::remove_flagged(const std::vector<std::uint8_t>& leaves) {
  const std::size_t total = size();
  std::size_t kept = 0;
  for (std::size_t i = 0; i < total; ++i) {
    if (i < leaves.size() && leaves[i]) continue;
    if (kept != i) move_particle(i, kept);
    ++kept;
  }
  resize(kept);
  return total - kept;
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
