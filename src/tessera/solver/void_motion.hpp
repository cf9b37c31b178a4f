#pragma once
// Kinematic void (docs/method.md, "Void particles"). Void particles exist only to keep the mesh
// whole around free surfaces (section 3.5); here they carry no hydrodynamics. A void particle
// that shares a face with material moves with that material, plus the volumetric-error
// correction of eq. (48) along the face normal toward it:
//   w = sum_k S_k (u_k + H_k V_ERR,k n_k) / sum_k S_k   over its material neighbours k,
// with H_k = C sqrt(A_k) / T (eq. 48) and n_k the unit normal toward neighbour k, so a
// material cell that is too large (V_ERR > 0) draws its void neighbour in (criterion iii).
// Any other void particle takes the mean velocity of its void neighbours and of its mirror
// images across the walls (weights S_k / d_k), one Jacobi sweep per step: the motion of the
// surfaces spreads into the void a cell per step, faster than any surface moves, and no void
// particle is ever faster than the material and the walls around it. The void has no
// pressure, exerts no force (criterion ii) and has no timestep of its own.
#include <vector>

#include "tessera/core/particles.hpp"
#include "tessera/mesh/geometry.hpp"
#include "tessera/mesh/mesh.hpp"
#include "tessera/solver/inflow_spec.hpp"
#include "tessera/solver/run_control.hpp"

namespace tessera {

class KinematicVoid {
 public:
  // Sets the velocity (u, v) of every void particle from the material velocities of the new
  // level and the void velocities of the old; material particles are untouched. Walls move
  // at the inflow speed on inflow apertures and are at rest elsewhere.
  void update_velocities(const Mesh& mesh, const PointPositions& points, const VoidControl& control,
                         const std::vector<InflowSpec>& inflow, Particles& particles);

 private:
  std::vector<double> new_u_, new_v_;
};

}  // namespace tessera
