#include "tessera/diagnostics/material_energies.hpp"

#include <algorithm>

namespace tessera {

void MaterialEnergies::compute(const Particles& p) {
  std::fill(of_material_.begin(), of_material_.end(), EnergyPair{});
  void_ = EnergyPair{};
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double m = p.mass[i];
    EnergyPair& sum = p.is_void[i] ? void_ : of_material_[static_cast<std::size_t>(p.material[i])];
    sum.kinetic += 0.5 * m * (p.u[i] * p.u[i] + p.v[i] * p.v[i]);
    sum.internal += m * p.internal_energy[i];
  }
}

std::vector<std::uint8_t> materials_with_matter(const Particles& initial, std::size_t n_materials,
                                                const std::vector<InflowSpec>& inflow) {
  std::vector<std::uint8_t> matter(n_materials, 0);
  for (std::size_t i = 0; i < initial.size(); ++i)
    if (!initial.is_void[i]) matter[static_cast<std::size_t>(initial.material[i])] = 1;
  for (const InflowSpec& spec : inflow)
    if (!spec.is_void) matter[static_cast<std::size_t>(spec.material)] = 1;
  return matter;
}

bool problem_has_void(const Particles& initial, const std::vector<InflowSpec>& inflow) {
  return std::any_of(initial.is_void.begin(), initial.is_void.end(),
                     [](std::uint8_t v) { return v != 0; }) ||
         std::any_of(inflow.begin(), inflow.end(), [](const InflowSpec& s) { return s.is_void; });
}

}  // namespace tessera
