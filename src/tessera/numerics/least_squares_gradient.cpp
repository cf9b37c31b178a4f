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
  const double half_difference = 0.5 * (mxx - myy);
  const double spread = std::sqrt(half_difference * half_difference + mxy * mxy);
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
  const double other_x = largest - myy;
  if (other_x * other_x + mxy * mxy > ex * ex + ey * ey) {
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

namespace {

// The gradients of F fields in one pass: each face's neighbour and weights are read once for
// all F, and each field's sum runs over the faces in the same order as alone (the same bits).
template <int F>
void gradient_pass(const Mesh& mesh, const int* neighbour, const double* wx, const double* wy,
                   const LeastSquaresGradient& lsq, const FieldGradient* fields) {
  const double* field[F];
  double* grad_x[F];
  double* grad_y[F];
  for (int j = 0; j < F; ++j) {
    field[j] = fields[j].field->data();
    grad_x[j] = fields[j].grad_x->data();
    grad_y[j] = fields[j].grad_y->data();
  }
  const int* offset = mesh.cell_face_offset.data();
  const auto n = static_cast<long>(mesh.n_cells);
#pragma omp parallel for schedule(guided)
  for (long c = 0; c < n; ++c) {
    double gx[F] = {}, gy[F] = {};
    if (!lsq.skipped(c)) {
      double own[F];
      for (int j = 0; j < F; ++j) own[j] = field[j][c];
      for (int k = offset[c]; k < offset[c + 1]; ++k) {
        const int nb = neighbour[k];
        for (int j = 0; j < F; ++j) {
          const double change = field[j][nb] - own[j];
          gx[j] += wx[k] * change;
          gy[j] += wy[k] * change;
        }
      }
    }
    for (int j = 0; j < F; ++j) {
      grad_x[j][c] = gx[j];
      grad_y[j][c] = gy[j];
    }
  }
}

}  // namespace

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
  // Up to four fields a pass (the hydro operator's density, pressure and two velocities).
  const FieldGradient* next = fields.begin();
  for (auto left = static_cast<long>(fields.size()); left > 0; left -= 4, next += 4) {
    switch (left >= 4 ? 4 : left) {
      case 4: gradient_pass<4>(mesh, neighbour, wx, wy, *this, next); break;
      case 3: gradient_pass<3>(mesh, neighbour, wx, wy, *this, next); break;
      case 2: gradient_pass<2>(mesh, neighbour, wx, wy, *this, next); break;
      default: gradient_pass<1>(mesh, neighbour, wx, wy, *this, next); break;
    }
  }
}

}  // namespace tessera
