#include "tessera/numerics/least_squares_gradient.hpp"

#include <cmath>

namespace tessera {

namespace {
// M's smaller eigenvalue below this fraction of its larger one: the neighbours lie (nearly) on
// one line (a ligament one cell thick, a fragment's pair of cells), so the data do not fix the
// gradient across it, and the full inverse would amplify round-off and any scatter across the
// line by up to 1 / sqrt of the ratio (docs/method.md, "Reconstruction and limiting"). The
// Voronoi cells of a lattice compressed 30:1 along one axis sit at this ratio.
constexpr double kIllConditioned = 1e-3;

// M^-1, or where M is ill-conditioned its pseudo-inverse along its principal direction alone
// (the gradient along the line of the neighbours, exact for linear fields, and none across).
void inverse_or_principal(double mxx, double mxy, double myy, double& ixx, double& ixy, double& iyy) {
  const double det = mxx * myy - mxy * mxy;
  const double half_trace = 0.5 * (mxx + myy);
  const double spread = std::hypot(0.5 * (mxx - myy), mxy);
  const double largest = half_trace + spread, smallest = half_trace - spread;
  if (smallest > kIllConditioned * largest && det > 0.0) {
    ixx = myy / det;
    ixy = -mxy / det;
    iyy = mxx / det;
    return;
  }
  ixx = ixy = iyy = 0.0;
  if (!(largest > 0.0)) return;  // no coupled neighbour
  // The principal eigenvector e of M: (mxy, largest - mxx) or (largest - myy, mxy), whichever
  // is the longer (both are e, up to length, when M is not diagonal).
  double ex = mxy, ey = largest - mxx;
  if (std::hypot(largest - myy, mxy) > std::hypot(ex, ey)) {
    ex = largest - myy;
    ey = mxy;
  }
  const double length2 = ex * ex + ey * ey;
  if (!(length2 > 0.0)) return;
  const double scale = 1.0 / (largest * length2);  // M+ = e e^T / (lambda |e|^2)
  ixx = scale * ex * ex;
  ixy = scale * ex * ey;
  iyy = scale * ey * ey;
}

}  // namespace

void LeastSquaresGradient::prepare(const Mesh& mesh, const PointPositions& points,
                                   const CellStencil& stencil, std::span<const std::uint8_t> skip) {
  const auto n = static_cast<long>(mesh.n_cells);
  const std::size_t entries = mesh.cell_faces.size();
  weight_x_.resize(entries);
  weight_y_.resize(entries);
  skip_.assign(skip.begin(), skip.end());
#pragma omp parallel for schedule(guided)
  for (long c = 0; c < n; ++c) {
    if (skipped(c)) continue;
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
    double ixx, ixy, iyy;
    inverse_or_principal(mxx, mxy, myy, ixx, ixy, iyy);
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
#pragma omp parallel for schedule(guided)
  for (long c = 0; c < n; ++c) {
    if (skipped(c)) {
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
