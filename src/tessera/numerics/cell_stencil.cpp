#include "tessera/numerics/cell_stencil.hpp"

namespace tessera {

void CellStencil::build(const Mesh& mesh, const PointPositions& points,
                        const std::vector<std::uint8_t>& face_coupled) {
  const auto n = static_cast<long>(mesh.n_cells);
  const std::size_t entries = mesh.cell_faces.size();
  neighbour.resize(entries);
  to_face_x.resize(entries);
  to_face_y.resize(entries);
#pragma omp parallel for schedule(guided)
  for (long c = 0; c < n; ++c) {
    for (int k = mesh.cell_face_offset[c]; k < mesh.cell_face_offset[c + 1]; ++k) {
      const int f = mesh.cell_faces[k];
      neighbour[k] = face_coupled[f] ? mesh.neighbour(f, static_cast<int>(c)) : static_cast<int>(c);
      to_face_x[k] = mesh.face_mid_x[f] - points.x[c];
      to_face_y[k] = mesh.face_mid_y[f] - points.y[c];
    }
  }
}

}  // namespace tessera
