#pragma once
// What has left the domain through each side of the box since the start, for the materials of
// interest (void particles are left out, as in diagnostics/totals.hpp): particles removed at an
// outflow, particles entering through an inflow aperture (counted negative), and the impulse
// and work of the boundary faces' pressures and tractions on the cells (walls, pistons,
// outflows). The materials' totals plus what has left are then constant to round-off, whatever
// the boundaries (tests/verification/test_boundaries.cpp).
#include <array>
#include <cstddef>
#include <vector>

#include "tessera/core/domain.hpp"
#include "tessera/core/particles.hpp"
#include "tessera/mesh/coordinates.hpp"
#include "tessera/mesh/mesh.hpp"

namespace tessera {

struct BoundaryFlow {
  // Indexed by Side; positive out of the domain.
  std::array<double, 4> mass{}, momentum_x{}, momentum_y{}, energy{};

  // A share of particle i leaves through `side` (1: all of it; a negative share enters), with
  // its specific momentum and energy.
  void add_particle(const Particles& particles, std::size_t i, Side side, double share = 1.0);
  // The hydro step's boundary faces: the cell received -dt p* n S and -dt p* u* S.
  void add_pressure_fluxes(double dt, const Mesh& mesh, const Coordinates& coordinates,
                           const Particles& particles, const std::vector<double>& face_pressure,
                           const std::vector<double>& face_velocity);
  // The deviatoric step's boundary faces: the cell received dt tau S and dt tau . w S.
  void add_traction_fluxes(double dt, const Mesh& mesh, const Coordinates& coordinates,
                           const Particles& particles,
                           const std::vector<double>& traction_x,
                           const std::vector<double>& traction_y,
                           const std::vector<double>& power);

  double total_mass() const { return mass[0] + mass[1] + mass[2] + mass[3]; }
  double total_momentum_x() const { return momentum_x[0] + momentum_x[1] + momentum_x[2] + momentum_x[3]; }
  double total_momentum_y() const { return momentum_y[0] + momentum_y[1] + momentum_y[2] + momentum_y[3]; }
  double total_energy() const { return energy[0] + energy[1] + energy[2] + energy[3]; }
};

}  // namespace tessera
