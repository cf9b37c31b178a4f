#include "tessera/solver/initial_masses.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace tessera {

std::vector<LatticeMassDeparture> lattice_mass_departures(const Particles& particles,
                                                          const Mesh& mesh,
                                                          std::span<const double> cell_volume,
                                                          std::span<const double> lattice_mass) {
  std::vector<char> on_side(mesh.n_cells, 0);
  for (std::size_t f = 0; f < mesh.n_faces(); ++f)
    if (mesh.is_boundary_face(f)) on_side[static_cast<std::size_t>(mesh.face_left[f])] = 1;

  int n_materials = 0;
  for (const int m : particles.material) n_materials = std::max(n_materials, m + 1);
  std::vector<LatticeMassDeparture> sums(static_cast<std::size_t>(n_materials));
  for (std::size_t i = 0; i < mesh.n_cells; ++i) {
    if (particles.is_void[i] || on_side[i]) continue;
    LatticeMassDeparture& sum = sums[static_cast<std::size_t>(particles.material[i])];
    sum.mesh_mass += particles.density[i] * cell_volume[i];
    sum.lattice_mass += lattice_mass[i];
  }
  std::vector<LatticeMassDeparture> departures;
  for (int m = 0; m < n_materials; ++m) {
    LatticeMassDeparture sum = sums[static_cast<std::size_t>(m)];
    sum.material = m;
    if (sum.lattice_mass > 0.0 && std::abs(sum.relative()) > kLatticeMassTolerance)
      departures.push_back(sum);
  }
  return departures;
}

}  // namespace tessera
