#pragma once
// The energies of each material and of the void (history.csv's per-material columns, the
// paper's Fig. 7: kinetic and internal energy of the projectile and of the target). Each
// material's sums are those compute_totals() makes, restricted to its non-void particles, so
// over the materials they add up to the totals; the void's are kept apart (section 3.5: void
// particles are not part of the problem's energy).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "tessera/core/particles.hpp"
#include "tessera/solver/inflow_spec.hpp"

namespace tessera {

struct EnergyPair {
  double kinetic = 0.0;   // [J/m] sum of m |u|^2 / 2
  double internal = 0.0;  // [J/m] sum of m e (e includes the elastic strain energy: the
                          // strength flux works on e, docs/method.md)
};

class MaterialEnergies {
 public:
  explicit MaterialEnergies(std::size_t n_materials) : of_material_(n_materials) {}

  // Sums serially in particle order (independent of the thread count); allocates nothing.
  void compute(const Particles& particles);

  // Non-void particles of material m.
  const EnergyPair& material(std::size_t m) const { return of_material_[m]; }
  // Every void particle, whatever its material.
  const EnergyPair& void_particles() const { return void_; }
  std::size_t n_materials() const { return of_material_.size(); }

 private:
  std::vector<EnergyPair> of_material_;
  EnergyPair void_;
};

// Which materials the problem uses for matter (1): those of a non-void initial particle or of
// a non-void inflow; the others (0) only ever make void, or nothing.
std::vector<std::uint8_t> materials_with_matter(const Particles& initial, std::size_t n_materials,
                                                const std::vector<InflowSpec>& inflow);

// Whether the problem has void: a void initial particle or a void inflow.
bool problem_has_void(const Particles& initial, const std::vector<InflowSpec>& inflow);

}  // namespace tessera
