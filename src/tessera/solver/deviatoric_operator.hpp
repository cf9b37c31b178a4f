#pragma once
// The deviatoric operator (paper section 3.4), U~ -> U^{n+1}, in three stages:
//   1. predicted cell stress s_bar from the strain rates of u~ and the rotation correction
//      (eqs 31-35);
//   2. the strength flux: least-squares gradients of s_bar, edge-interpolated stresses at each
//      face midpoint (37-38), their average (36), and the face traction tau = s_avg n with its
//      work at the face velocity w = u* n + u_tt t (39-41, in the Cartesian form of
//      docs/method.md, "The updates in per-particle form"); one flux per face, applied to both
//      cells with opposite signs;
//   3. the definitive stress from time-centred strain rates and rotation (42-43), returned
//      radially onto the yield surface (44); equivalent plastic strain accumulated.
// Materials without strength carry zero deviatoric stress; faces between void and material
// carry no traction (section 3.5, criterion ii); slip interfaces (frictionless, section 4.3)
// carry only a compressive normal deviatoric stress, s_nn <= 0, s_tt = 0, and none once parted. Density is not changed (rho^{n+1} = rho~).
#include <cstdint>
#include <vector>

#include "tessera/core/particles.hpp"
#include "tessera/material/material.hpp"
#include "tessera/mesh/coordinates.hpp"
#include "tessera/mesh/geometry.hpp"
#include "tessera/mesh/mesh.hpp"
#include "tessera/solver/cell_coupling.hpp"
#include "tessera/solver/step_timings.hpp"

namespace tessera {

class DeviatoricOperator {
 public:

  // particles hold U~ on entry and U^{n+1} on exit. face_velocity: u* of every face from the
  // hydro operator of this step (its left cell's view); face_parted: 1 where the hydro step
  // let the two sides part (free surfaces, frictionless interfaces in tension).
  void apply(double dt, const Mesh& mesh, const PointPositions& points,
             const CellCoupling& coupling, const Coordinates& coordinates,
             const MaterialTable& materials,
             const std::vector<double>& face_velocity,
             const std::vector<std::uint8_t>& face_parted, Particles& particles);

  // The traction tau_k on each face's left cell and its power tau_k . w_k, from the last
  // apply() (zero on free surfaces and parted faces).
  const std::vector<double>& face_traction_x() const { return face_traction_x_; }
  const std::vector<double>& face_traction_y() const { return face_traction_y_; }
  const std::vector<double>& face_power() const { return face_power_; }

  // Plastic work done in the last apply(), summed over particles [J per metre of depth].
  double plastic_work() const { return plastic_work_; }
  // Wall time in each part of apply() so far (solver/step_timings.hpp).
  const DeviatoricTimings& timings() const { return timings_; }

 private:
  struct VelocityGradient {
    std::vector<double> u_x, u_y, v_x, v_y;
  };
  void velocity_gradient(const Mesh& mesh, const CellCoupling& coupling,
                         const Particles& particles, VelocityGradient& out);
  void predict_stress(double dt, const Coordinates& coordinates, const MaterialTable& materials,
                      const Particles& particles);
  void strength_flux(double dt, const Mesh& mesh, const PointPositions& points,
                     const CellCoupling& coupling, const Coordinates& coordinates,
                     const std::vector<double>& face_velocity,
                     const std::vector<std::uint8_t>& face_parted, Particles& particles);
  void final_stress(double dt, const Coordinates& coordinates, const MaterialTable& materials,
                    Particles& particles);

  std::vector<double> velocity_x_, velocity_y_;  // at all points
  VelocityGradient hydro_gradient_, final_gradient_;  // of u~ and of u^{n+1}
  std::vector<double> shear_modulus_;
  std::vector<double> predicted_xx_, predicted_yy_, predicted_xy_;  // s_bar, at all points
  std::vector<double> predicted_xx_gx_, predicted_xx_gy_, predicted_yy_gx_, predicted_yy_gy_;
  std::vector<double> predicted_xy_gx_, predicted_xy_gy_;
  std::vector<double> face_traction_x_, face_traction_y_, face_power_;
  std::vector<double> plastic_work_per_particle_;
  DeviatoricTimings timings_;
  double plastic_work_ = 0.0;
};

}  // namespace tessera
