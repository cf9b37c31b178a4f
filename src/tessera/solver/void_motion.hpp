#pragma once
// Kinematic void (docs/method.md, "Void particles"). Void particles exist only to keep the mesh
// whole around free surfaces (section 3.5); here they carry no hydrodynamics. A void particle
// that shares a face with material moves with that material's normal velocity at each face,
// plus a pull along the face normal toward it that removes a fifth of the material cell's area
// error within the step: the least squares over its material neighbours k
//   min_w sum_k S_k (w . n_k - b_k)^2 + alpha sum_k S_k |w - mean|^2,
//   b_k = u_k . n_k + d_k / dt,  d_k = (1/5) 2 (A_k - m_k / rho_k) / S_void,k,
//   mean = sum_k S_k (u_k + d_k n_k / dt) / sum_k S_k,  alpha = 0.1
// (moving the particle by d along n moves the face by d / 2; S_void,k, the length of cell k's
// faces with void, shares the correction among its void neighbours), so a material cell that
// is too large (V_ERR > 0, eq. 46) draws its void neighbours in (criterion iii) and one too
// small pushes them out. The mean fills in what the normals leave free (along a flat surface,
// the tangent); where a void particle sits in a corner between two surfaces it follows each
// one's normal motion, which the mean of their velocities does not. The pull stops half the
// material cell's size sqrt(m / rho) short of the material particle, and pushes a nearer void
// particle back out to there: b_k <= u_k . n_k + (gap_k - size_k / 2) / dt.
// Any other void particle takes the mean velocity of its void neighbours and of its mirror
// images across the walls (weights S_k / d_k), one Jacobi sweep per step: the motion of the
// surfaces spreads into the void a cell per step, faster than any surface moves, and no void
// particle is ever faster than the material and the walls around it. The void has no
// pressure, exerts no force (criterion ii) and has no timestep of its own.
#include <vector>

#include "tessera/core/particles.hpp"
#include "tessera/mesh/coordinates.hpp"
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
  void update_velocities(double dt, const Mesh& mesh, const PointPositions& points,
                         const Coordinates& coordinates, const std::vector<InflowSpec>& inflow,
                         Particles& particles);

 private:
  std::vector<double> new_u_, new_v_;
  std::vector<double> void_face_length_;  // per material cell: its faces with void
};

}  // namespace tessera
