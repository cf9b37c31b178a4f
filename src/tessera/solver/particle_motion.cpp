#include "tessera/solver/particle_motion.hpp"

#include <cmath>
#include <numbers>

namespace tessera {

namespace {

// How close to a reflective side (in cell sizes 2V/P) a generator follows its cell's centroid
// normal to that side. One cell (the cells touching the wall) keeps a square lattice's first
// column out of the wall; a hexagonal lattice struck at Mach 27 along its rows needs the next
// cell too, whose particle otherwise overtakes the first one against the wall; three sizes
// reach it and stay clear of the second row of a channel's side walls once a shock along the
// channel has thinned the cells (docs/method.md, "Particle motion").
constexpr double kWallBand = 3.0;

}  // namespace

void generator_velocity(const Mesh& mesh, const PointPositions& points,
                        const std::vector<double>& face_velocity_left,
                        const std::vector<double>& face_velocity_right,
                        const std::vector<double>& cell_u, const std::vector<double>& cell_v,
                        const Domain& domain, std::vector<double>& velocity_x,
                        std::vector<double>& velocity_y) {
  const auto n = static_cast<long>(mesh.n_cells);
  velocity_x.resize(n);
  velocity_y.resize(n);
  // The work is in the cells near walls and boundaries, which lie together in the index range:
  // chunks on demand share it out (guided's first chunk, half the range, could take it all).
#pragma omp parallel for schedule(dynamic, 1024)
  for (long c = 0; c < n; ++c) {
    const int ci = static_cast<int>(c);
    const int begin = mesh.cell_face_offset[c], end = mesh.cell_face_offset[c + 1];
    velocity_x[c] = cell_u[c];
    velocity_y[c] = cell_v[c];
    // Which walls the cell touches (a corner image is not a wall face of its own).
    bool x_wall = false, y_wall = false;
    const int last_ghost_face = mesh.cell_touches_ghost[c] ? end : begin;  // none to look at
    for (int k = begin; k < last_ghost_face; ++k) {
      const int f = mesh.cell_faces[k];
      if (!mesh.is_wall_face(f)) continue;
      const std::size_t g = static_cast<std::size_t>(mesh.face_right[f]) - mesh.n_cells;
      if (mesh.is_corner_image(g)) continue;
      const Side side = mesh.ghost_face_side(f);
      x_wall = x_wall || side == Side::x_min || side == Side::x_max;
      y_wall = y_wall || side == Side::y_min || side == Side::y_max;
    }
    // Or its generator lies within kWallBand cell sizes of a reflective side.
    const double xp = points.x[c], yp = points.y[c];
    // For any polygon P >= 2 sqrt(pi V), so its size 2V/P is at most sqrt(V / pi): a generator
    // farther than kWallBand sqrt(V / pi) from a wall needs no perimeter.
    const double widest_band_squared = kWallBand * kWallBand * mesh.cell_area[c] / std::numbers::pi;
    const auto near = [&](Side side, double distance) {
      return domain.kind(side) == BoundaryKind::wall && distance * distance < widest_band_squared &&
             distance < kWallBand * cell_size(mesh, static_cast<std::size_t>(c));
    };
    x_wall = x_wall || near(Side::x_min, xp - domain.x_min) || near(Side::x_max, domain.x_max - xp);
    y_wall = y_wall || near(Side::y_min, yp - domain.y_min) || near(Side::y_max, domain.y_max - yp);
    if (!x_wall && !y_wall) continue;
    // The centroid of the polygon, from triangles about the particle.
    double twice_area = 0.0, cx = 0.0, cy = 0.0;
    for (int k = begin; k < end; ++k) {
      const int f = mesh.cell_faces[k];
      const int a = mesh.first_vertex(f, ci);
      const int b = a == mesh.face_vertex_a[f] ? mesh.face_vertex_b[f] : mesh.face_vertex_a[f];
      const double ax = mesh.vertex_x[a] - xp, ay = mesh.vertex_y[a] - yp;
      const double bx = mesh.vertex_x[b] - xp, by = mesh.vertex_y[b] - yp;
      const double cross = ax * by - bx * ay;
      twice_area += cross;
      cx += cross * (ax + bx);
      cy += cross * (ay + by);
    }
    cx = xp + cx / (3.0 * twice_area);
    cy = yp + cy / (3.0 * twice_area);
    double sx = 0.0, sy = 0.0;
    for (int k = begin; k < end; ++k) {
      const int f = mesh.cell_faces[k];
      const bool is_left = mesh.face_left[f] == ci;
      const double outward = is_left ? face_velocity_left[f] : -face_velocity_right[f];
      const double swept = outward * mesh.face_length[f];
      sx += swept * (mesh.face_mid_x[f] - cx);
      sy += swept * (mesh.face_mid_y[f] - cy);
    }
    if (x_wall) velocity_x[c] = sx / (0.5 * twice_area);
    if (y_wall) velocity_y[c] = sy / (0.5 * twice_area);
  }
}

}  // namespace tessera
