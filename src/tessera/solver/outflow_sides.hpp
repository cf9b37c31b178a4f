#pragma once
// Outflow sides (docs/method.md, "Boundaries"): transmissive sides of the box, beyond which lies
// each boundary cell's own state (the boundary faces' fluxes, solver/hydro_operator.cpp and
// solver/deviatoric_operator.cpp). The faces on the side stay on it, so a boundary cell's
// thermodynamic volume runs on past the side while its particle, moving with the gas,
// approaches it. A particle within half its cell's size of an outflow side leaves the run,
// before its cell, squeezed against the side, could limit the step or the particle cross the
// side; what it carries is counted in the boundary flow of that side.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "tessera/core/domain.hpp"
#include "tessera/core/particles.hpp"
#include "tessera/mesh/mesh.hpp"
#include "tessera/solver/boundary_flow.hpp"

namespace tessera {

class OutflowSides {
 public:
  explicit OutflowSides(const Domain& domain);

  // Removes the particles at an outflow side (mesh: the particles' mesh of this step, before
  // they moved), counting them in `flow`. Returns how many went; the mesh must then be rebuilt.
  std::size_t remove_particles_at_sides(const Mesh& mesh, Particles& particles, BoundaryFlow& flow);

 private:
  Domain domain_;
  bool any_ = false;
  std::vector<std::uint8_t> leaving_;  // work array, per particle
};

}  // namespace tessera
