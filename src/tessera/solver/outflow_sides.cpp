#include "tessera/solver/outflow_sides.hpp"

#include "tessera/mesh/geometry.hpp"

namespace tessera {

namespace {

// The distance of (x, y) from `side`, inward.
double distance_from(const Domain& d, Side side, double x, double y) {
  switch (side) {
    case Side::x_min: return x - d.x_min;
    case Side::x_max: return d.x_max - x;
    case Side::y_min: return y - d.y_min;
    case Side::y_max: return d.y_max - y;
  }
  return 0.0;
}

}  // namespace

OutflowSides::OutflowSides(const Domain& domain) : domain_(domain) {
  for (const Side side : kSides) any_ = any_ || domain.kind(side) == BoundaryKind::outflow;
}

std::size_t OutflowSides::remove_particles_at_sides(const Mesh& mesh, Particles& particles,
                                                    BoundaryFlow& flow) {
  if (!any_) return 0;
  const std::size_t n = particles.size();
  leaving_.assign(n, 0);
  std::size_t leaving = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double reach = 0.5 * cell_size(mesh, i);
    for (const Side side : kSides) {
      if (domain_.kind(side) != BoundaryKind::outflow ||
          distance_from(domain_, side, particles.x[i], particles.y[i]) >= reach)
        continue;
      flow.add_particle(particles, i, side);
      leaving_[i] = 1;
      ++leaving;
      break;
    }
  }
  if (leaving > 0) particles.remove_flagged(leaving_);
  return leaving;
}

}  // namespace tessera
