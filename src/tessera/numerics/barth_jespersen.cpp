#include "tessera/numerics/barth_jespersen.hpp"

#include <algorithm>

namespace tessera {

double barth_jespersen_factor(const Mesh& mesh, const CellStencil& stencil,
                              const std::vector<double>& field, double grad_x, double grad_y,
                              int c, double insignificant) {
  const int begin = mesh.cell_face_offset[c], end = mesh.cell_face_offset[c + 1];
  const double own = field[c];
  double lowest = own, highest = own;
  for (int k = begin; k < end; ++k) {
    const double value = field[stencil.neighbour[k]];  // own value when not coupled
    lowest = std::min(lowest, value);
    highest = std::max(highest, value);
  }
  // psi = min over the faces of (highest - own) / delta for delta > 0 and (lowest - own) /
  // delta for delta < 0. Each numerator is fixed and of the sign of its deltas, so each minimum
  // is at the largest |delta| (division is monotone, so this is the same to the bit).
  double rising = 0.0, falling = 0.0;
  for (int k = begin; k < end; ++k) {
    const double delta = grad_x * stencil.to_face_x[k] + grad_y * stencil.to_face_y[k];
    if (delta > insignificant)
      rising = std::max(rising, delta);
    else if (delta < -insignificant)
      falling = std::min(falling, delta);
  }
  double psi = 1.0;
  if (rising > 0.0) psi = std::min(psi, (highest - own) / rising);
  if (falling < 0.0) psi = std::min(psi, (lowest - own) / falling);
  return std::max(0.0, psi);
}

bool gradient_is_smooth(const Mesh& mesh, const CellStencil& stencil,
                        const std::vector<double>& grad_x, const std::vector<double>& grad_y,
                        int c) {
  // |g_p - g_c| <= max(|g_c|, |g_p|) / 2, compared squared.
  const double gx = grad_x[c], gy = grad_y[c];
  const double own = gx * gx + gy * gy;
  for (int k = mesh.cell_face_offset[c]; k < mesh.cell_face_offset[c + 1]; ++k) {
    const int p = stencil.neighbour[k];
    if (p == c || static_cast<std::size_t>(p) >= mesh.n_cells) continue;  // not coupled, or an image
    const double nx = grad_x[p], ny = grad_y[p];
    const double dx = nx - gx, dy = ny - gy;
    if (4.0 * (dx * dx + dy * dy) > std::max(own, nx * nx + ny * ny)) return false;
  }
  return true;
}

}  // namespace tessera
