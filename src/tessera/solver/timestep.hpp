#pragma once
// The stable timestep (docs/method.md, "Timestep (choice)"):
//   dt = CFL min_i h_i / (c_i + |du|_i)
// with h_i = 2 V_i / P_i (twice the cell area over its perimeter: half the spacing on square
// and hexagonal lattices, small on slivers, but not small when two particles come close inside
// well-shaped cells; docs/method.md), c_i the signal speed of the particle and |du|_i the
// largest normal velocity difference with a neighbour. V_i is the smaller of the cell's area
// and its own volume m / rho, so a cell the mesh gives more room than it has is not emptied
// in one step (the kinematic void's cells: their area).
#include <cstddef>
#include <vector>

#include "tessera/core/particles.hpp"
#include "tessera/mesh/coordinates.hpp"
#include "tessera/mesh/geometry.hpp"
#include "tessera/mesh/mesh.hpp"

namespace tessera {

// signal_speed: per particle, the fastest wave speed (the sound speed for a fluid).
// With void_has_step false (the kinematic void, which has no waves of its own) void cells do
// not limit the step and a material cell does not count the velocity of a void neighbour: the
// step comes from the materials alone. Only when there is no material at all do the void
// cells set it, by the relative normal velocity of their neighbours (no cell crossed in one
// step).
struct StableStep {
  double dt;         // CFL times the smallest crossing time
  std::size_t cell;  // the cell that sets it (the lowest index among equals)
};
StableStep cfl_timestep(const Mesh& mesh, const Coordinates& coordinates,
                        const Particles& particles, const std::vector<double>& signal_speed,
                        double cfl, bool void_has_step);

// The terms of one cell's crossing time h / (c + |du|), for reports on the limiting cell.
struct CellStepTerms {
  double size;           // h = 2 V / P [m]
  double signal_speed;   // c [m/s] (zero for a kinematic void cell)
  double approach_speed; // |du| [m/s], the fastest normal closing or opening with a neighbour
};
CellStepTerms cell_step_terms(const Mesh& mesh, const Coordinates& coordinates,
                              const Particles& particles, const std::vector<double>& signal_speed,
                              std::size_t cell, bool void_has_step);

}  // namespace tessera
