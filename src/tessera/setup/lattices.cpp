#include "tessera/setup/lattices.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace tessera {

namespace {

// First row or column index that can reach `offset` from the box edge, one early for safety.
double first_index(double offset, double step) {
  return std::max(0.0, std::floor(offset / step) - 1.0);
}

bool inside(const BoundingBox& window, double x, double y) {
  return x >= window.x_min && x <= window.x_max && y >= window.y_min && y <= window.y_max;
}

}  // namespace

double lattice_cell_area(Lattice lattice, double spacing) {
  const double row_fraction = lattice == Lattice::hexagonal ? 0.5 * std::sqrt(3.0) : 1.0;
  return row_fraction * spacing * spacing;
}

std::vector<Point> lattice_points(Lattice lattice, double spacing, const BoundingBox& box,
                                  const BoundingBox& window) {
  const double h = spacing;
  const double row_step = lattice == Lattice::hexagonal ? 0.5 * std::sqrt(3.0) * h : h;
  // First row and column that can reach the window (the odd-row shift is at most h/2).
  const double j_first = first_index(window.y_min - box.y_min, row_step);
  const double i_first = first_index(window.x_min - box.x_min, h);
  const double y_last = std::min(box.y_max - 0.25 * row_step, window.y_max);
  const double x_last = std::min(box.x_max - 0.25 * h, window.x_max);
  std::vector<Point> points;
  for (double j = j_first;; ++j) {
    const double y = box.y_min + (j + 0.5) * row_step;
    if (y > y_last) break;
    const bool odd_row = lattice == Lattice::hexagonal && std::fmod(j, 2.0) == 1.0;
    const double shift = odd_row ? 0.5 * h : 0.0;
    for (double i = i_first;; ++i) {
      const double x = box.x_min + (i + 0.5) * h + shift;
      if (x > x_last) break;
      if (y >= window.y_min && x >= window.x_min) points.push_back({x, y});
    }
  }
  return points;
}

LatticeFill graded_lattice_points(double spacing, const GradedSpacing& grading,
                                  const BoundingBox& box, const BoundingBox& window) {
  const bool rows_along_x = grading.from == BoxEdge::y_min || grading.from == BoxEdge::y_max ||
                            grading.from == BoxEdge::y_centre;
  const bool both_ways = grading.from == BoxEdge::x_centre || grading.from == BoxEdge::y_centre;
  const bool from_upper = grading.from == BoxEdge::x_max || grading.from == BoxEdge::y_max;
  // Normal: away from the edge (both ways from the middle line); tangential: along the rows,
  // from the box's lower corner.
  const double low = rows_along_x ? box.y_min : box.x_min, high = rows_along_x ? box.y_max : box.x_max;
  const double normal_extent = both_ways ? 0.5 * (high - low) : high - low;
  const double tangential_min = rows_along_x ? box.x_min : box.y_min;
  const double tangential_max = rows_along_x ? box.x_max : box.y_max;
  const double window_min = rows_along_x ? window.x_min : window.y_min;
  LatticeFill fill;
  double row_start = 0.0;  // distance of row k's near side from the edge (or middle line)
  for (double step = spacing;; row_start += step, step *= grading.growth) {
    const double row_centre = row_start + 0.5 * step;
    if (row_centre > normal_extent - 0.25 * step) break;
    double normals[2];
    int n_normals = 1;
    if (both_ways) {
      normals[0] = 0.5 * (low + high) - row_centre;
      normals[1] = 0.5 * (low + high) + row_centre;
      n_normals = 2;
    } else {
      normals[0] = from_upper ? high - row_centre : low + row_centre;
    }
    for (int side = 0; side < n_normals; ++side) {
      for (double i = first_index(window_min - tangential_min, step);; ++i) {
        const double along = tangential_min + (i + 0.5) * step;
        if (along > tangential_max - 0.25 * step) break;
        const double x = rows_along_x ? along : normals[side];
        const double y = rows_along_x ? normals[side] : along;
        if (!inside(window, x, y)) continue;
        fill.points.push_back({x, y});
        fill.cell_area.push_back(step * step);
      }
    }
  }
  return fill;
}

namespace {

// The n points of the ring between radii `inner` and `outer` about the centre, at its
// mid-radius and angles (j + rotation) 2 pi / n, each with its share of the ring's area.
void add_ring(const Annulus& annulus, double inner, double outer, long n, double rotation,
              const BoundingBox& window, LatticeFill& fill) {
  const double radius = 0.5 * (inner + outer);
  const double angular_step = 2.0 * std::numbers::pi / static_cast<double>(n);
  const double cell_area = std::numbers::pi * (outer * outer - inner * inner) / static_cast<double>(n);
  for (long j = 0; j < n; ++j) {
    const double angle = (static_cast<double>(j) + rotation) * angular_step;
    const double x = annulus.centre_x + radius * std::cos(angle);
    const double y = annulus.centre_y + radius * std::sin(angle);
    if (!inside(window, x, y)) continue;
    fill.points.push_back({x, y});
    fill.cell_area.push_back(cell_area);
  }
}

}  // namespace

LatticeFill ring_lattice_points(const Annulus& annulus, const RingLattice& rings,
                                const BoundingBox& window) {
  const double ring_width = (annulus.outer_radius - annulus.inner_radius) / rings.n_rings;
  LatticeFill fill;
  for (int i = 0; i < rings.n_rings; ++i) {
    const double inner = annulus.inner_radius + i * ring_width;
    add_ring(annulus, inner, inner + ring_width, rings.n_per_ring, rings.rotation + 0.5 * i,
             window, fill);
  }
  return fill;
}

LatticeFill concentric_lattice_points(const Annulus& annulus, double spacing, double growth,
                                      const BoundingBox& window) {
  const double thickness = annulus.outer_radius - annulus.inner_radius;
  LatticeFill fill;
  if (growth == 1.0) {
    const int n_rings = std::max(1, static_cast<int>(std::lround(thickness / spacing)));
    const double ring_width = thickness / n_rings;
    for (int i = 0; i < n_rings; ++i) {
      const double inner = annulus.inner_radius + i * ring_width;
      const double radius = inner + 0.5 * ring_width;
      const long n = std::max(3L, std::lround(2.0 * std::numbers::pi * radius / spacing));
      add_ring(annulus, inner, inner + ring_width, n, 0.5 * (i % 2), window, fill);
    }
    return fill;
  }
  // h (g^n - 1)/(g - 1) = R1 - R0 for n rings, rounded, then every width scaled to end at R1.
  const int n_rings = std::max(
      1, static_cast<int>(std::lround(std::log1p(thickness * (growth - 1.0) / spacing) / std::log(growth))));
  const double scale = thickness * (growth - 1.0) / (spacing * (std::pow(growth, n_rings) - 1.0));
  double inner = annulus.inner_radius, width = spacing * scale;
  for (int i = 0; i < n_rings; ++i, inner += width, width *= growth) {
    const double outer = i == n_rings - 1 ? annulus.outer_radius : inner + width;
    const long n = std::max(3L, std::lround(2.0 * std::numbers::pi * 0.5 * (inner + outer) / (outer - inner)));
    add_ring(annulus, inner, outer, n, 0.5 * (i % 2), window, fill);
  }
  return fill;
}

}  // namespace tessera
