#pragma once
// How far each material's first masses are from what its regions' lattices give (docs/method.md,
// "Initial masses"). A region gives each of its particles its lattice cell's area, its share of
// the region's shape; the particle's mass is then density x the area of its first cell, so that
// the thermodynamic and geometric volumes agree at the start. The two agree where the lattice
// beside a body continues its own (same spacing, points lined up). Beside a lattice of another
// spacing or alignment (a finer projectile in a coarser void, a plate out of line with the void
// around it) the faces do not lie on the body's boundary, and the material holds more or less
// mass than density x its shape's area: that is reported.
#include <span>
#include <vector>

#include "tessera/core/particles.hpp"
#include "tessera/mesh/mesh.hpp"

namespace tessera {

// A material's mass further than this fraction from its lattices' is reported.
inline constexpr double kLatticeMassTolerance = 5e-3;

struct LatticeMassDeparture {
  int material = 0;
  double mesh_mass = 0.0;     // [kg/m] sum of density x first cell volume
  double lattice_mass = 0.0;  // [kg/m] sum of density x lattice cell area
  double relative() const { return (mesh_mass - lattice_mass) / lattice_mass; }
};

// The non-void materials whose mass from their first cells departs from their lattices' by
// more than kLatticeMassTolerance, in material order. lattice_mass: each particle's density x
// lattice cell area. Cells on a wall or outflow side are left out of both sums (a lattice cell
// cut by the domain's side is no reference).
std::vector<LatticeMassDeparture> lattice_mass_departures(const Particles& particles,
                                                          const Mesh& mesh,
                                                          std::span<const double> cell_volume,
                                                          std::span<const double> lattice_mass);

}  // namespace tessera
