#pragma once
// Initial particle positions: a region is a shape filled by a lattice; the fill rule decides
// which region owns each point.
#include <cstddef>
#include <span>
#include <vector>

#include "tessera/core/domain.hpp"
#include "tessera/setup/lattices.hpp"
#include "tessera/setup/shapes.hpp"

namespace tessera {

struct RegionGeometry {
  Shape shape;
  Lattice lattice = Lattice::square;
  double spacing = 0.0;    // h [m]; for rings, the ring width
  double jitter = 0.0;     // largest random displacement per coordinate, as a fraction of h
  GradedSpacing grading;   // square lattice only
  RingLattice rings;       // rings lattice only (the shape is then an Annulus)
};

struct RegionFill {
  std::vector<Point> points;         // the region's particles
  std::vector<double> cell_area;     // each particle's lattice cell area [m^2]
  std::size_t covered_by_later = 0;  // its points dropped because a later region claims them
};

// The fill rule: region k keeps its (jittered) lattice points inside its shape and inside the
// domain, except those inside the shape of any later region (later regions override earlier
// ones). The jitter is uniform random with a fixed seed per region, so fills are reproducible.
std::vector<RegionFill> fill_regions(std::span<const RegionGeometry> regions, const Domain& domain);

// The area of region k's share of space: the part of its shape inside the domain that no later
// region claims (the fill rule's, whatever the lattice), by the midpoint rule on a grid of at most
// kAreaSamples square cells over its bounding box within the domain (relative error about
// 2 sqrt(1 / kAreaSamples) for a square region).
inline constexpr double kAreaSamples = 2e6;
double owned_area(std::span<const RegionGeometry> regions, std::size_t k, const Domain& domain);

}  // namespace tessera
