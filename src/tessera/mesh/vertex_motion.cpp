#include "tessera/mesh/vertex_motion.hpp"

#include <algorithm>
#include <cmath>

#include "tessera/core/gather_in_order.hpp"
#include "tessera/core/sort_into_rows.hpp"

namespace tessera {

namespace {
// How strongly a vertex keeps to its affine motion where its faces leave the correction free
// (alpha above: a share of the faces' normal matrix, whose trace is sum_f S_f).
constexpr double kAffineRegularisation = 0.1;
// A face shorter than this fraction of its two points' distance at the build is a sliver: its
// two vertices are one vertex of nearly co-circular points (below).
constexpr double kSliver = 1e-3;
// Sweeps of the least squares per step (VertexMotion::correct_toward_fluxes).
constexpr int kSweeps = 2;
}  // namespace

// Vertices joined by a sliver face at the build are one vertex of nearly co-circular points:
// each is named by the lowest vertex of its cluster (union by the lowest index).
void VertexMotion::mesh_built(const PointPositions& points, Mesh& mesh) {
  const auto n_vertices = static_cast<long>(mesh.n_vertices());
  const auto n_faces = static_cast<long>(mesh.n_faces());
  std::vector<int>& root = mesh.vertex_cluster;
  root.resize(n_vertices);
#pragma omp parallel for schedule(static)
  for (long v = 0; v < n_vertices; ++v) root[v] = static_cast<int>(v);
  // The slivers are found in threads; they are few, and joined serially (the clusters do not
  // depend on the order: each is named by its lowest vertex).
  const auto is_sliver = [&](long f) {
    const int l = mesh.face_left[f], r = mesh.face_right[f];
    const double dx = points.x[r] - points.x[l], dy = points.y[r] - points.y[l];
    return mesh.face_length[f] * mesh.face_length[f] < kSliver * kSliver * (dx * dx + dy * dy);
  };
  gather_in_order(
      n_faces, slivers_, share_start_, [&](long f) { return is_sliver(f) ? 1L : 0L; },
      [](long f, int* at) { *at = static_cast<int>(f); });
  const auto find = [&](int v) {
    while (root[v] != v) v = root[v] = root[root[v]];
    return v;
  };
  for (const int f : slivers_) {
    const int a = find(mesh.face_vertex_a[f]), b = find(mesh.face_vertex_b[f]);
    if (a != b) root[std::max(a, b)] = std::min(a, b);
  }
  // Only a sliver's vertices can belong to a cluster of more than one.
  for (const int f : slivers_) {
    root[mesh.face_vertex_a[f]] = find(mesh.face_vertex_a[f]);
    root[mesh.face_vertex_b[f]] = find(mesh.face_vertex_b[f]);
  }
  faces_known_ = false;
}

// Each vertex's faces and each cluster's vertices, as compressed rows in ascending order, from
// the mesh alone (so a restart finds the same).
void VertexMotion::find_vertex_faces(const Mesh& mesh) {
  const std::size_t n_vertices = mesh.n_vertices();
  const auto n_faces = static_cast<long>(mesh.n_faces());
  // Entry 2f is face f at its vertex a, 2f + 1 at its vertex b.
  sort_into_rows(
      static_cast<long>(n_vertices), 2 * n_faces,
      [&](long e) { return (e & 1) ? mesh.face_vertex_b[e >> 1] : mesh.face_vertex_a[e >> 1]; },
      vertex_face_offset_, vertex_faces_, next_);
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < vertex_faces_.size(); ++k) vertex_faces_[k] >>= 1;
  // Clusters: rows by their lowest vertex, empty for a vertex that is not one.
  sort_into_rows(
      static_cast<long>(n_vertices), static_cast<long>(n_vertices), [&](long v) { return mesh.vertex_cluster[v]; },
      cluster_start_, cluster_members_, next_);
  // Each cluster's faces, its vertices' rows one after the other (a face joining two of its
  // vertices comes twice), and which ways a wall leaves it free to move.
  const auto n_clusters = static_cast<long>(n_vertices);
  cluster_face_offset_.resize(n_vertices + 1);
  cluster_face_offset_[0] = 0;
  for (long k = 0; k < n_clusters; ++k) {
    int count = 0;
    for (int m = cluster_start_[k]; m < cluster_start_[k + 1]; ++m) {
      const int v = cluster_members_[m];
      count += vertex_face_offset_[v + 1] - vertex_face_offset_[v];
    }
    cluster_face_offset_[k + 1] = cluster_face_offset_[k] + count;
  }
  cluster_faces_.resize(static_cast<std::size_t>(cluster_face_offset_[n_vertices]));
  cluster_slides_.resize(n_vertices);
#pragma omp parallel for schedule(guided)
  for (long k = 0; k < n_clusters; ++k) {
    int j = cluster_face_offset_[k];
    bool slide_x = true, slide_y = true;  // free to move along x, along y
    for (int m = cluster_start_[k]; m < cluster_start_[k + 1]; ++m) {
      const int v = cluster_members_[m];
      for (int i = vertex_face_offset_[v]; i < vertex_face_offset_[v + 1]; ++i) cluster_faces_[j++] = vertex_faces_[i];
      const VertexConstraint c = mesh.vertex_constraint[static_cast<std::size_t>(v)];
      slide_x = slide_x && c != VertexConstraint::on_x_wall && c != VertexConstraint::corner;
      slide_y = slide_y && c != VertexConstraint::on_y_wall && c != VertexConstraint::corner;
    }
    cluster_slides_[k] = static_cast<std::uint8_t>((slide_x ? 1 : 0) | (slide_y ? 2 : 0));
  }
  faces_known_ = true;
}

// The corrections of this step: r_f, what each face's affine motion falls short of its flux's
// displacement (dt u* less the normal part of the mean of its vertices' affine displacements,
// on the faces as they were at level n), then kSweeps damped block-Jacobi sweeps of the least
// squares over all faces, min sum_f S_f (n_f . (c_a + c_b) / 2 - r_f)^2 + alpha |c|^2: each
// cluster of vertices takes the least-squares correction of what its faces still fall short
// (a vertex alone would leave about 40 %: three faces, two coordinates); the sweeps share
// it with the faces' other vertices.
void VertexMotion::correct_toward_fluxes(std::span<const double> face_displacement, Mesh& mesh) {
  const auto n_faces = static_cast<long>(mesh.n_faces());
  const auto n_clusters = static_cast<long>(cluster_start_.size()) - 1;
  shortfall_.resize(n_faces);
  held_.resize(n_faces);
  residual_.resize(n_faces);
  entry_x_.resize(cluster_faces_.size());
  entry_y_.resize(cluster_faces_.size());
  cluster_inverse_.resize(3 * n_clusters);
  held_cluster_.resize(n_clusters);
  step_x_.resize(mesh.n_vertices());
  step_y_.resize(mesh.n_vertices());
#pragma omp parallel for schedule(guided)
  for (long f = 0; f < n_faces; ++f) {
    const double target = face_displacement[f];
    held_[f] = std::isnan(target) ? 0 : 1;
    if (!held_[f]) {
      shortfall_[f] = 0.0;
      continue;
    }
    const int a = mesh.face_vertex_a[f], b = mesh.face_vertex_b[f];
    const double dx = 0.5 * (affine_step_x_[a] + affine_step_x_[b]);
    const double dy = 0.5 * (affine_step_y_[a] + affine_step_y_[b]);
    shortfall_[f] = target - (dx * mesh.face_normal_x[f] + dy * mesh.face_normal_y[f]);
  }
  // The first sweep, with each cluster's normal matrix, sum_f S_f n n^T + alpha (sum_f S_f) I
  // over its vertices' faces, inverted (the rows a wall holds fixed left out) and kept for the
  // next: nothing is corrected yet, so what its faces fall short is the shortfall.
#pragma omp parallel for schedule(guided)
  for (long k = 0; k < n_clusters; ++k) {
    double xx = 0.0, xy = 0.0, yy = 0.0, length = 0.0, bx = 0.0, by = 0.0;
    for (int j = cluster_face_offset_[k]; j < cluster_face_offset_[k + 1]; ++j) {
      const int f = cluster_faces_[j];
      // S_f n_f of each of the cluster's faces that a flux holds (0 for the others).
      const double s = held_[f] ? mesh.face_length[f] : 0.0;
      const double nx = mesh.face_normal_x[f], ny = mesh.face_normal_y[f];
      entry_x_[j] = s * nx;
      entry_y_[j] = s * ny;
      xx += s * nx * nx;
      xy += s * nx * ny;
      yy += s * ny * ny;
      length += s;
      bx += entry_x_[j] * shortfall_[f];
      by += entry_y_[j] * shortfall_[f];
    }
    const bool slide_x = (cluster_slides_[k] & 1) != 0, slide_y = (cluster_slides_[k] & 2) != 0;
    held_cluster_[k] = length > 0.0 ? 1 : 0;
    xx += kAffineRegularisation * length;
    yy += kAffineRegularisation * length;
    double* inverse = &cluster_inverse_[3 * k];
    inverse[0] = inverse[1] = inverse[2] = 0.0;
    const double determinant = xx * yy - xy * xy;
    if (slide_x && slide_y && determinant > 0.0) {
      inverse[0] = yy / determinant;
      inverse[1] = -xy / determinant;
      inverse[2] = xx / determinant;
    } else if (slide_x && !slide_y && xx > 0.0) {
      inverse[0] = 1.0 / xx;  // along its wall only
    } else if (slide_y && !slide_x && yy > 0.0) {
      inverse[2] = 1.0 / yy;
    }
    const double dx = inverse[0] * bx + inverse[1] * by, dy = inverse[1] * bx + inverse[2] * by;
    for (int m = cluster_start_[k]; m < cluster_start_[k + 1]; ++m) {
      step_x_[cluster_members_[m]] = dx;
      step_y_[cluster_members_[m]] = dy;
    }
  }
  for (int sweep = 1; sweep < kSweeps; ++sweep) {
#pragma omp parallel for schedule(guided)
    for (long f = 0; f < n_faces; ++f) {
      if (!held_[f]) continue;  // (its weight is 0)
      const int a = mesh.face_vertex_a[f], b = mesh.face_vertex_b[f];
      residual_[f] = shortfall_[f] - 0.5 * ((step_x_[a] + step_x_[b]) * mesh.face_normal_x[f] +
                                            (step_y_[a] + step_y_[b]) * mesh.face_normal_y[f]);
    }
#pragma omp parallel for schedule(guided)
    for (long k = 0; k < n_clusters; ++k) {
      if (!held_cluster_[k]) continue;  // no face holds it (void, or no vertex): no correction
      double bx = 0.0, by = 0.0;
      for (int j = cluster_face_offset_[k]; j < cluster_face_offset_[k + 1]; ++j) {
        const double r = residual_[cluster_faces_[j]];
        bx += entry_x_[j] * r;
        by += entry_y_[j] * r;
      }
      const double* inverse = &cluster_inverse_[3 * k];
      const double dx = inverse[0] * bx + inverse[1] * by, dy = inverse[1] * bx + inverse[2] * by;
      for (int m = cluster_start_[k]; m < cluster_start_[k + 1]; ++m) {
        step_x_[cluster_members_[m]] += dx;
        step_y_[cluster_members_[m]] += dy;
      }
    }
  }
}

bool VertexMotion::move(const PointPositions& points, std::span<const double> face_displacement,
                        std::span<const std::uint8_t> may_tangle, Mesh& mesh) {
  const auto n_vertices = static_cast<long>(mesh.n_vertices());
  const bool correct = !face_displacement.empty();
  if (correct && !faces_known_) find_vertex_faces(mesh);
  affine_x_.resize(n_vertices);
  affine_y_.resize(n_vertices);
  affine_step_x_.resize(n_vertices);
  affine_step_y_.resize(n_vertices);
  // The affine motion: each vertex where its triangle's moved points put it.
#pragma omp parallel for schedule(guided)
  for (long v = 0; v < n_vertices; ++v) {
    double x = 0.0, y = 0.0;
    for (int j = 0; j < 3; ++j) {
      const int p = mesh.vertex_point[3 * v + j];
      const double w = mesh.vertex_weight[3 * v + j];
      x += w * points.x[p];
      y += w * points.y[p];
    }
    affine_x_[v] = x;
    affine_y_[v] = y;
    // Its affine displacement in this step: from where the affine motion had put it (its
    // position less its offset), none across the wall it lies on.
    const VertexConstraint c = mesh.vertex_constraint[v];
    const bool fixed_x = c == VertexConstraint::on_x_wall || c == VertexConstraint::corner;
    const bool fixed_y = c == VertexConstraint::on_y_wall || c == VertexConstraint::corner;
    affine_step_x_[v] = fixed_x ? 0.0 : x - (mesh.vertex_x[v] - mesh.vertex_offset_x[v]);
    affine_step_y_[v] = fixed_y ? 0.0 : y - (mesh.vertex_y[v] - mesh.vertex_offset_y[v]);
  }
  if (correct) correct_toward_fluxes(face_displacement, mesh);
#pragma omp parallel for schedule(guided)
  for (long v = 0; v < n_vertices; ++v) {
    if (correct) {
      mesh.vertex_offset_x[v] += step_x_[v];
      mesh.vertex_offset_y[v] += step_y_[v];
    }
    // A wall vertex slides along its wall: keep its coordinate normal to the wall; a corner
    // vertex stays put.
    const VertexConstraint constraint = mesh.vertex_constraint[v];
    if (constraint == VertexConstraint::corner) continue;
    if (constraint != VertexConstraint::on_x_wall) mesh.vertex_x[v] = affine_x_[v] + mesh.vertex_offset_x[v];
    if (constraint != VertexConstraint::on_y_wall) mesh.vertex_y[v] = affine_y_[v] + mesh.vertex_offset_y[v];
  }
  return compute_face_and_cell_geometry(points, mesh, may_tangle);
}

}  // namespace tessera
