#include "tessera/solver/particle_motion.hpp"

#include <algorithm>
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
// The share of a near-wall cell's speed normal to the wall from which its generator follows the
// centroid in full (gas striking the wall or drawn away from it); below it the centroid only
// holds the generator back from the wall (a flow along the wall). 0.1 left Toro's test 3 on a
// hexagonal lattice between walls with a density scatter of 0.67 % in its shocked slab, 0.3
// 0.51 % and |v| 8.7e-4 u*, 1 (the share itself) 0.47 % and 1.0e-3 u* (docs/method.md,
// "Particle motion").
constexpr double kNormalShare = 0.3;

// Along one axis, the velocity of a generator near a wall on that axis (`wall_low`: the wall is
// the axis's low side), from eq. (45)'s `own`, its cell centroid's `centroid` and the share
// `normal_share` (0 to 1) of the cell's speed that is normal to the wall: the centroid's where
// the flow strikes the wall or leaves it, and where it runs along the wall the one of the two
// that carries the generator less toward the wall, blended between (so the motion is
// continuous in the velocity). A cell at rest counts as striking.
double near_wall_velocity(double own, double centroid, double normal_share, bool wall_low) {
  const double no_faster = wall_low ? std::max(own, centroid) : std::min(own, centroid);
  const double weight = std::min(1.0, normal_share / kNormalShare);
  return weight * centroid + (1.0 - weight) * no_faster;
}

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
    bool x_low = false, x_high = false, y_low = false, y_high = false;
    const int last_ghost_face = mesh.cell_touches_ghost[c] ? end : begin;  // none to look at
    for (int k = begin; k < last_ghost_face; ++k) {
      const int f = mesh.cell_faces[k];
      if (!mesh.is_wall_face(f)) continue;
      const std::size_t g = static_cast<std::size_t>(mesh.face_right[f]) - mesh.n_cells;
      if (mesh.is_corner_image(g)) continue;
      const Side side = mesh.ghost_face_side(f);
      x_low = x_low || side == Side::x_min;
      x_high = x_high || side == Side::x_max;
      y_low = y_low || side == Side::y_min;
      y_high = y_high || side == Side::y_max;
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
    const double to_x_min = xp - domain.x_min, to_x_max = domain.x_max - xp;
    const double to_y_min = yp - domain.y_min, to_y_max = domain.y_max - yp;
    x_low = x_low || near(Side::x_min, to_x_min);
    x_high = x_high || near(Side::x_max, to_x_max);
    y_low = y_low || near(Side::y_min, to_y_min);
    y_high = y_high || near(Side::y_max, to_y_max);
    if (!x_low && !x_high && !y_low && !y_high) continue;
    // Between two walls of an axis (a channel a few cells wide), the nearer one.
    const bool x_wall_low = x_low && (!x_high || to_x_min <= to_x_max);
    const bool y_wall_low = y_low && (!y_high || to_y_min <= to_y_max);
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
    const double speed = std::hypot(cell_u[c], cell_v[c]);
    const double share_x = speed > 0.0 ? std::abs(cell_u[c]) / speed : 1.0;
    const double share_y = speed > 0.0 ? std::abs(cell_v[c]) / speed : 1.0;
    if (x_low || x_high)
      velocity_x[c] = near_wall_velocity(cell_u[c], sx / (0.5 * twice_area), share_x, x_wall_low);
    if (y_low || y_high)
      velocity_y[c] = near_wall_velocity(cell_v[c], sy / (0.5 * twice_area), share_y, y_wall_low);
  }
}

}  // namespace tessera
