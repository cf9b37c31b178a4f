#include "tessera/numerics/ghost_values.hpp"

namespace tessera {

void extend_to_ghosts(const Mesh& mesh, const std::vector<double>& values, MirrorParity parity,
                      std::vector<double>& out) {
  out.resize(mesh.n_points());
  const auto n = static_cast<long>(mesh.n_cells);
#pragma omp parallel for schedule(guided)
  for (long i = 0; i < n; ++i) out[i] = values[i];
  extend_to_ghosts_in_place(mesh, parity, out);
}

void extend_to_ghosts_in_place(const Mesh& mesh, MirrorParity parity, std::vector<double>& field) {
  const std::size_t n = mesh.n_cells;
  field.resize(mesh.n_points());
  const auto n_ghosts = static_cast<long>(mesh.n_ghosts());
#pragma omp parallel for schedule(guided)
  for (long g = 0; g < n_ghosts; ++g) {
    const double value = field[mesh.ghost_source[g]];
    const bool flips = (parity == MirrorParity::odd_in_x && mesh.ghost_flip_u[g]) ||
                       (parity == MirrorParity::odd_in_y && mesh.ghost_flip_v[g]) ||
                       (parity == MirrorParity::odd_in_each && (mesh.ghost_flip_u[g] != mesh.ghost_flip_v[g]));
    field[n + g] = flips ? -value : value;
  }
}

}  // namespace tessera
