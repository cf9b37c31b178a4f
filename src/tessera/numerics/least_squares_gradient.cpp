#include "tessera/numerics/least_squares_gradient.hpp"

namespace tessera {

namespace {
// det M below this fraction of (trace M)^2 means the neighbours are (nearly) collinear.
constexpr double kSingularFraction = 1e-10;
}

void LeastSquaresGradient::prepare(const Mesh& mesh, const PointPositions& points,
                                   const CellStencil& stencil, std::span<const std::uint8_t> skip) {
  const auto n = static_cast<long>(mesh.n_cells);
  const std::size_t entries = mesh.cell_faces.size();
  weight_x_.resize(entries);
  weight_y_.resize(entries);
  skip_.assign(skip.begin(), skip.end());
  const bool any_skipped = !skip_.empty();
#pragma omp parallel for schedule(static)
  for (long c = 0; c < n; ++c) {
    if (any_skipped && skip_[c]) continue;
    const int begin = mesh.cell_face_offset[c], end = mesh.cell_face_offset[c + 1];
    double mxx = 0.0, mxy = 0.0, myy = 0.0;
    for (int k = begin; k < end; ++k) {
      const int nb = stencil.neighbour[k];
      if (nb == c) continue;  // not coupled
      const double dx = points.x[nb] - points.x[c], dy = points.y[nb] - points.y[c];
      const double w = mesh.face_length[mesh.cell_faces[k]];
      mxx += w * dx * dx;
      mxy += w * dx * dy;
      myy += w * dy * dy;
    }
    const double det = mxx * myy - mxy * mxy;
    const double trace = mxx + myy;
    const bool singular = det <= kSingularFraction * trace * trace;
    const double ixx = singular ? 0.0 : myy / det, ixy = singular ? 0.0 : -mxy / det,
                 iyy = singular ? 0.0 : mxx / det;
    for (int k = begin; k < end; ++k) {
      const int nb = stencil.neighbour[k];
      if (nb == c) {
        weight_x_[k] = weight_y_[k] = 0.0;
        continue;
      }
      const double dx = points.x[nb] - points.x[c], dy = points.y[nb] - points.y[c];
      const double w = mesh.face_length[mesh.cell_faces[k]];
      weight_x_[k] = w * (ixx * dx + ixy * dy);
      weight_y_[k] = w * (ixy * dx + iyy * dy);
    }
  }
}

void LeastSquaresGradient::gradients(const Mesh& mesh, const CellStencil& stencil,
                                     std::initializer_list<FieldGradient> fields) const {
  const auto n = static_cast<long>(mesh.n_cells);
  for (const FieldGradient& f : fields) {
    f.grad_x->resize(n);
    f.grad_y->resize(n);
  }
  const int* neighbour = stencil.neighbour.data();
  const double* wx = weight_x_.data();
  const double* wy = weight_y_.data();
  const bool any_skipped = !skip_.empty();
#pragma omp parallel for schedule(static)
  for (long c = 0; c < n; ++c) {
    if (any_skipped && skip_[c]) {
      for (const FieldGradient& f : fields) (*f.grad_x)[c] = (*f.grad_y)[c] = 0.0;
      continue;
    }
    const int begin = mesh.cell_face_offset[c], end = mesh.cell_face_offset[c + 1];
    for (const FieldGradient& f : fields) {
      const double* field = f.field->data();
      const double own = field[c];
      double gx = 0.0, gy = 0.0;
      for (int k = begin; k < end; ++k) {
        const double change = field[neighbour[k]] - own;
        gx += wx[k] * change;
        gy += wy[k] * change;
      }
      (*f.grad_x)[c] = gx;
      (*f.grad_y)[c] = gy;
    }
  }
}

}  // namespace tessera
