#include "tessera/setup/regions.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>

namespace tessera {

namespace {

constexpr std::uint64_t kJitterSeed = 20020301;  // any fixed number: fills are reproducible

// Uniform in [-1, 1) from the top 53 bits of the generator; std::mt19937_64 is specified
// exactly by the standard, so the jitter is the same with every compiler.
double uniform_signed(std::mt19937_64& generator) {
  return 2.0 * static_cast<double>(generator() >> 11) * 0x1.0p-53 - 1.0;
}

LatticeFill region_lattice(const RegionGeometry& region, const BoundingBox& window) {
  if (region.lattice == Lattice::rings)
    return ring_lattice_points(std::get<Annulus>(region.shape), region.rings, window);
  if (region.lattice == Lattice::concentric) {
    // A circle is the annulus from radius 0.
    const Annulus annulus = std::holds_alternative<Annulus>(region.shape)
                                ? std::get<Annulus>(region.shape)
                                : Annulus{std::get<Circle>(region.shape).centre_x,
                                          std::get<Circle>(region.shape).centre_y, 0.0,
                                          std::get<Circle>(region.shape).radius};
    return concentric_lattice_points(annulus, region.spacing, region.grading.growth, window);
  }
  const BoundingBox box = bounding_box(region.shape);
  if (region.lattice == Lattice::square && region.grading.growth != 1.0)
    return graded_lattice_points(region.spacing, region.grading, box, window);
  LatticeFill fill;
  fill.points = lattice_points(region.lattice, region.spacing, box, window);
  fill.cell_area.assign(fill.points.size(), lattice_cell_area(region.lattice, region.spacing));
  return fill;
}

}  // namespace

std::vector<RegionFill> fill_regions(std::span<const RegionGeometry> regions,
                                     const Domain& domain) {
  std::vector<RegionFill> fills(regions.size());
  for (std::size_t k = 0; k < regions.size(); ++k) {
    const RegionGeometry& region = regions[k];
    std::mt19937_64 generator(kJitterSeed + k);
    const double max_shift = region.jitter * region.spacing;
    const double margin = region.spacing;  // more than any jitter displacement
    const BoundingBox window{domain.x_min - margin, domain.x_max + margin, domain.y_min - margin,
                             domain.y_max + margin};
    const LatticeFill lattice = region_lattice(region, window);
    for (std::size_t n = 0; n < lattice.points.size(); ++n) {
      Point p = lattice.points[n];
      if (max_shift > 0.0) {
        p.x += max_shift * uniform_signed(generator);
        p.y += max_shift * uniform_signed(generator);
      }
      if (!contains(region.shape, p.x, p.y) || !domain.contains(p.x, p.y)) continue;
      bool covered = false;
      for (std::size_t later = k + 1; later < regions.size() && !covered; ++later)
        covered = contains(regions[later].shape, p.x, p.y);
      if (covered) {
        ++fills[k].covered_by_later;
      } else {
        fills[k].points.push_back(p);
        fills[k].cell_area.push_back(lattice.cell_area[n]);
      }
    }
  }
  return fills;
}

double owned_area(std::span<const RegionGeometry> regions, std::size_t k, const Domain& domain) {
  const BoundingBox box = bounding_box(regions[k].shape);
  const double x0 = std::max(box.x_min, domain.x_min), x1 = std::min(box.x_max, domain.x_max);
  const double y0 = std::max(box.y_min, domain.y_min), y1 = std::min(box.y_max, domain.y_max);
  if (!(x1 > x0 && y1 > y0)) return 0.0;
  const double cell = std::sqrt((x1 - x0) * (y1 - y0) / kAreaSamples);
  const long nx = std::max(1L, std::lround((x1 - x0) / cell));
  const long ny = std::max(1L, std::lround((y1 - y0) / cell));
  const double dx = (x1 - x0) / static_cast<double>(nx), dy = (y1 - y0) / static_cast<double>(ny);
  long inside = 0;
#pragma omp parallel for schedule(static) reduction(+ : inside)
  for (long j = 0; j < ny; ++j) {
    const double y = y0 + (static_cast<double>(j) + 0.5) * dy;
    for (long i = 0; i < nx; ++i) {
      const double x = x0 + (static_cast<double>(i) + 0.5) * dx;
      if (!contains(regions[k].shape, x, y)) continue;
      bool covered = false;
      for (std::size_t later = k + 1; later < regions.size() && !covered; ++later)
        covered = contains(regions[later].shape, x, y);
      if (!covered) ++inside;
    }
  }
  return static_cast<double>(inside) * dx * dy;
}

}  // namespace tessera
