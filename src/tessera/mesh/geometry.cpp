#include "tessera/mesh/geometry.hpp"

#include <cmath>

namespace tessera {

namespace {
// A face at a free surface shorter than this fraction of its two points' distance may turn over.
constexpr double kSurfaceSliver = 1e-2;
}  // namespace

void update_point_positions(const Particles& particles, const Mesh& mesh, PointPositions& points) {
  const std::size_t n = mesh.n_cells, n_points = mesh.n_points();
  points.x.resize(n_points);
  points.y.resize(n_points);
  const auto n_cells = static_cast<long>(n), n_ghosts = static_cast<long>(mesh.n_ghosts());
#pragma omp parallel for schedule(guided)
  for (long i = 0; i < n_cells; ++i) {
    points.x[i] = particles.x[i];
    points.y[i] = particles.y[i];
  }
#pragma omp parallel for schedule(guided)
  for (long g = 0; g < n_ghosts; ++g) {
    const int s = mesh.ghost_source[g];
    points.x[n + g] = (mesh.ghost_mirror_x[g] ? -particles.x[s] : particles.x[s]) + mesh.ghost_shift_x[g];
    points.y[n + g] = (mesh.ghost_mirror_y[g] ? -particles.y[s] : particles.y[s]) + mesh.ghost_shift_y[g];
  }
}

void update_point_weights(const Particles& particles, const Mesh& mesh, PointPositions& points) {
  const std::size_t n_points = mesh.n_points();
  points.weight.resize(n_points);
  const auto n = static_cast<long>(n_points);
#pragma omp parallel for schedule(guided)
  for (long i = 0; i < n; ++i) points.weight[i] = particles.power_weight[mesh.particle_of(static_cast<int>(i))];
}

double cell_size(const Mesh& mesh, std::size_t c) {
  double perimeter = 0.0;
  for (int k = mesh.cell_face_offset[c]; k < mesh.cell_face_offset[c + 1]; ++k)
    perimeter += mesh.face_length[mesh.cell_faces[k]];
  return 2.0 * mesh.cell_area[c] / perimeter;
}

void mark_cells_touching_ghosts(Mesh& mesh) {
  const auto n = static_cast<long>(mesh.n_cells);
  mesh.cell_touches_ghost.resize(mesh.n_cells);
#pragma omp parallel for schedule(static)
  for (long c = 0; c < n; ++c) {
    bool touches = false;
    for (int k = mesh.cell_face_offset[c]; k < mesh.cell_face_offset[c + 1]; ++k)
      touches = touches || mesh.is_ghost_face(static_cast<std::size_t>(mesh.cell_faces[k]));
    mesh.cell_touches_ghost[c] = touches ? 1 : 0;
  }
}

bool compute_face_and_cell_geometry(const PointPositions& points, Mesh& mesh,
                                    std::span<const std::uint8_t> may_tangle) {
  const auto tangle_allowed = [&](int c) {
    return !may_tangle.empty() && may_tangle[static_cast<std::size_t>(c)] != 0;
  };
  const auto n_faces = static_cast<long>(mesh.n_faces());
  mesh.face_length.resize(n_faces);
  mesh.face_normal_x.resize(n_faces);
  mesh.face_normal_y.resize(n_faces);
  mesh.face_mid_x.resize(n_faces);
  mesh.face_mid_y.resize(n_faces);
  bool valid = true;
#pragma omp parallel for schedule(guided) reduction(&& : valid)
  for (long f = 0; f < n_faces; ++f) {
    const int a = mesh.face_vertex_a[f], b = mesh.face_vertex_b[f];
    const double dx = mesh.vertex_x[b] - mesh.vertex_x[a];
    const double dy = mesh.vertex_y[b] - mesh.vertex_y[a];
    // sqrt, not std::hypot: hypot guards against overflow (lengths here are far from it) and
    // costs several times more.
    const double length = std::sqrt(dx * dx + dy * dy);
    mesh.face_length[f] = length;
    mesh.face_normal_x[f] = length > 0.0 ? dy / length : 0.0;
    mesh.face_normal_y[f] = length > 0.0 ? -dx / length : 0.0;
    mesh.face_mid_x[f] = 0.5 * (mesh.vertex_x[a] + mesh.vertex_x[b]);
    mesh.face_mid_y[f] = 0.5 * (mesh.vertex_y[a] + mesh.vertex_y[b]);
    // The normal (dy, -dx) must point from the left point towards the right one.
    const int l = mesh.face_left[f], r = mesh.face_right[f];
    const double separation =
        dy * (points.x[r] - points.x[l]) - dx * (points.y[r] - points.y[l]);
    const bool free_face =
        tangle_allowed(l) && (mesh.is_boundary_face(f) || tangle_allowed(mesh.particle_of(r)));
    // A free surface's face (between a cell that may tangle and one that may not) may turn
    // over while it is a sliver of its points' distance: it carries no force (p* = 0, criterion
    // ii) and a volume flux of its length, and its two vertices, corrected each toward its own
    // faces' fluxes (mesh/vertex_motion.hpp), part where it had nearly shrunk to a point.
    const bool sliver_at_surface =
        !mesh.is_boundary_face(f) && tangle_allowed(l) != tangle_allowed(mesh.particle_of(r)) &&
        length * length < kSurfaceSliver * kSurfaceSliver *
                              ((points.x[r] - points.x[l]) * (points.x[r] - points.x[l]) +
                               (points.y[r] - points.y[l]) * (points.y[r] - points.y[l]));
    valid = valid && (separation > 0.0 || free_face || sliver_at_surface);
  }
  const auto n_cells = static_cast<long>(mesh.n_cells);
  mesh.cell_area.resize(n_cells);
#pragma omp parallel for schedule(guided) reduction(&& : valid)
  for (long c = 0; c < n_cells; ++c) {
    // Shoelace formula over the counter-clockwise polygon, about the cell's own point.
    const double xc = points.x[c], yc = points.y[c];
    double twice_area = 0.0;
    for (int k = mesh.cell_face_offset[c]; k < mesh.cell_face_offset[c + 1]; ++k) {
      const int f = mesh.cell_faces[k];
      const int a = mesh.first_vertex(f, static_cast<int>(c));
      const int b = a == mesh.face_vertex_a[f] ? mesh.face_vertex_b[f] : mesh.face_vertex_a[f];
      twice_area += (mesh.vertex_x[a] - xc) * (mesh.vertex_y[b] - yc) -
                    (mesh.vertex_x[b] - xc) * (mesh.vertex_y[a] - yc);
    }
    mesh.cell_area[c] = 0.5 * twice_area;
    valid = valid && (twice_area > 0.0 || tangle_allowed(static_cast<int>(c)));
  }
  return valid;
}

}  // namespace tessera
