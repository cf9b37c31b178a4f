#include "tessera/solver/volume_matching.hpp"

#include <algorithm>
#include <cmath>

namespace tessera {

namespace {
constexpr int kSweeps = 6;
// Weighted Jacobi: 2/3 damps the checkerboard mode of a Laplacian as fast as any.
constexpr double kRelaxation = 2.0 / 3.0;
// A cell whose |V_ERR| is within this is left alone, so that where no cell needs a weight
// every weight stays exactly 0: a square lattice's co-circular ties then stay exact ties,
// which the triangulation's repair settles without exact arithmetic (at 76,800 particles the
// rebuilds took 8.0 s with no dead band, 6.7 s with 1e-4, 6.1 s with 1e-3).
constexpr double kDeadBand = 1e-3;
// The most a void particle is moved aside at a rebuild, as a fraction of its cell's size (in
// the low-velocity impact the moves stay well within it: 0.25 and 0.5 gave the same bits).
constexpr double kVoidMoveFraction = 0.25;
}  // namespace

double VolumeMatching::update_weights(const Mesh& mesh, const PointPositions& points,
                                      const Coordinates& coordinates,
                                      const VolumeMatchingControl& control, Particles& particles) {
  const auto n = static_cast<long>(mesh.n_cells);
  const std::span<const double> volume = coordinates.cell_volume(mesh);
  const std::span<const double> area = coordinates.face_area(mesh);
  const auto n_faces = static_cast<long>(mesh.n_faces());
  coupling_.resize(n_faces);
  residual_.assign(n, 0.0);
  diagonal_.assign(n, 0.0);
  change_.assign(n, 0.0);
  next_change_.assign(n, 0.0);
  weight_change_.assign(n, 0.0);
  // dV / dw of each face, A / (2 d).
#pragma omp parallel for schedule(guided)
  for (long f = 0; f < n_faces; ++f) {
    const int l = mesh.face_left[f], r = mesh.face_right[f];
    const double dx = points.x[r] - points.x[l], dy = points.y[r] - points.y[l];
    coupling_[f] = area[f] / (2.0 * std::sqrt(dx * dx + dy * dy));
  }
  double largest = 0.0;
#pragma omp parallel for schedule(guided) reduction(max : largest)
  for (long c = 0; c < n; ++c) {
    if (particles.is_void[c]) continue;
    const double thermodynamic = particles.volume(c);
    const double residual = thermodynamic - volume[c];
    largest = std::max(largest, std::abs(residual) / thermodynamic);
    residual_[c] = std::abs(residual) > kDeadBand * thermodynamic ? residual : 0.0;
    for (int k = mesh.cell_face_offset[c]; k < mesh.cell_face_offset[c + 1]; ++k) {
      const int f = mesh.cell_faces[k];
      if (!mesh.is_boundary_face(f)) diagonal_[c] += coupling_[f];
    }
  }
  for (int sweep = 0; sweep < kSweeps; ++sweep) {
#pragma omp parallel for schedule(guided)
    for (long c = 0; c < n; ++c) {
      if (particles.is_void[c] || !(diagonal_[c] > 0.0)) continue;
      double applied = 0.0;  // (L dw)_c
      for (int k = mesh.cell_face_offset[c]; k < mesh.cell_face_offset[c + 1]; ++k) {
        const int f = mesh.cell_faces[k];
        if (mesh.is_boundary_face(f)) continue;
        const int j = mesh.neighbour_particle(f, static_cast<int>(c));
        const double other = particles.is_void[j] ? 0.0 : change_[j];
        applied += coupling_[f] * (change_[c] - other);
      }
      next_change_[c] = change_[c] + kRelaxation * (residual_[c] - applied) / diagonal_[c];
    }
    change_.swap(next_change_);
  }
  limit_changes(mesh, points, control, particles);
  return largest;
}

long VolumeMatching::move_void_aside(const Mesh& mesh, const PointPositions& points,
                                     const Domain& domain, Particles& particles) {
  const auto n = static_cast<long>(mesh.n_cells);
  // Per material cell: the area its clamped weight change left undone, over its faces with void.
  shortfall_.assign(n, 0.0);
#pragma omp parallel for schedule(guided)
  for (long c = 0; c < n; ++c) {
    if (particles.is_void[c]) continue;
    const double undone = (change_[c] - weight_change_[c]) * diagonal_[c];
    if (undone == 0.0) continue;
    double void_length = 0.0;
    for (int k = mesh.cell_face_offset[c]; k < mesh.cell_face_offset[c + 1]; ++k) {
      const int f = mesh.cell_faces[k];
      if (!mesh.is_boundary_face(f) && particles.is_void[mesh.neighbour_particle(f, static_cast<int>(c))])
        void_length += mesh.face_length[f];
    }
    if (void_length > 0.0) shortfall_[c] = undone / void_length;
  }
  long moved = 0;
#pragma omp parallel for schedule(guided) reduction(+ : moved)
  for (long j = 0; j < n; ++j) {
    if (!particles.is_void[j]) continue;
    const int ji = static_cast<int>(j);
    double dx = 0.0, dy = 0.0, length = 0.0;
    for (int k = mesh.cell_face_offset[j]; k < mesh.cell_face_offset[j + 1]; ++k) {
      const int f = mesh.cell_faces[k];
      if (mesh.is_boundary_face(f)) continue;
      const int p = mesh.neighbour(f, ji);  // c itself, or its image across a periodic seam
      const int c = mesh.particle_of(p);
      if (particles.is_void[c] || shortfall_[c] == 0.0) continue;
      // Moving this void particle by delta away from c along their join moves their face by
      // delta / 2 and gives c S delta / 2 of area: delta = 2 x c's shortfall per face length.
      const double ux = points.x[j] - points.x[p], uy = points.y[j] - points.y[p];
      const double d = std::sqrt(ux * ux + uy * uy);
      const double delta = 2.0 * shortfall_[c];
      dx += mesh.face_length[f] * delta * ux / d;
      dy += mesh.face_length[f] * delta * uy / d;
      length += mesh.face_length[f];
    }
    if (length == 0.0) continue;
    dx /= length;
    dy /= length;
    const double limit = kVoidMoveFraction * cell_size(mesh, static_cast<std::size_t>(j));
    const double distance = std::sqrt(dx * dx + dy * dy);
    if (distance > limit) {
      dx *= limit / distance;
      dy *= limit / distance;
    }
    if (!domain.contains(particles.x[j] + dx, particles.y[j] + dy)) continue;
    particles.x[j] += dx;
    particles.y[j] += dy;
    ++moved;
  }
  return moved;
}

void VolumeMatching::keep_margins(const Mesh& mesh, const PointPositions& points,
                                  const VolumeMatchingControl& control, Particles& particles) {
  change_.assign(mesh.n_cells, 0.0);
  weight_change_.assign(mesh.n_cells, 0.0);
  limit_changes(mesh, points, control, particles);
}

// Every face stays at least face_margin d from both its points: |w_i - w_j| <= B =
// (1 - 2 face_margin) d^2 after the change. Each side of a face between material cells may use
// half of the room left (beside void, whose weight does not change, all of it), so the bound
// holds whatever the neighbour does; a face already beyond it (its points have moved closer)
// moves the weights back to it.
void VolumeMatching::limit_changes(const Mesh& mesh, const PointPositions& points,
                                   const VolumeMatchingControl& control, Particles& particles) {
  const auto n = static_cast<long>(mesh.n_cells);
  const double room = 1.0 - 2.0 * control.face_margin;
#pragma omp parallel for schedule(guided)
  for (long c = 0; c < n; ++c) {
    if (particles.is_void[c]) continue;
    double low = -INFINITY, high = INFINITY;
    for (int k = mesh.cell_face_offset[c]; k < mesh.cell_face_offset[c + 1]; ++k) {
      const int f = mesh.cell_faces[k];
      if (mesh.is_boundary_face(f)) continue;
      const int p = mesh.neighbour(f, static_cast<int>(c));
      const int j = mesh.particle_of(p);
      const double dx = points.x[p] - points.x[c], dy = points.y[p] - points.y[c];
      const double bound = room * (dx * dx + dy * dy);
      const double difference = particles.power_weight[c] - particles.power_weight[j];
      const double share = particles.is_void[j] ? 1.0 : 0.5;
      low = std::max(low, -share * (bound + difference));
      high = std::min(high, share * (bound - difference));
    }
    weight_change_[c] = std::max(low, std::min(high, change_[c]));
  }
#pragma omp parallel for schedule(guided)
  for (long c = 0; c < n; ++c)
    if (!particles.is_void[c]) particles.power_weight[c] += weight_change_[c];
}

}  // namespace tessera
