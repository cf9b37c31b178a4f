#pragma once
// The hydrodynamic operator, U^n -> U~ (paper section 3.3, eqs 27-30), in the per-particle
// form of docs/method.md ("The updates in per-particle form"), geometry of level n:
//   V~   = V^n + dt sum_k u*_k S_k                      (29)
//   m u~ = m u^n - dt sum_k p*_k n_k S_k                (27, momentum)
//   m E~ = m E^n - dt sum_k p*_k u*_k S_k               (27, energy)
// where n_k is the outward normal and u*_k the outward normal velocity. One Riemann problem per
// face on piecewise-linear (MUSCL) reconstructions of rho, p and velocity at the face midpoint;
// each face flux is applied to both cells with opposite signs, so volume, momentum and energy
// are conserved to round-off within the materials of interest. The material has no strength in
// this step. At free surfaces the material sees p* = 0 and its own velocity; with the paper's
// hydrodynamic void the void sees a piston (section 3.5), so only the void's fluxes are not
// conservative there; the kinematic void (the default) takes no part in this operator. A wall face on
// an inflow aperture (section 4.4) is a piston moving inward at the inflow speed.
#include <cstdint>
#include <memory>
#include <vector>

#include "tessera/core/particles.hpp"
#include "tessera/material/material.hpp"
#include "tessera/mesh/coordinates.hpp"
#include "tessera/mesh/geometry.hpp"
#include "tessera/mesh/mesh.hpp"
#include "tessera/riemann/riemann_solver.hpp"
#include "tessera/solver/cell_coupling.hpp"
#include "tessera/solver/hydro_face_rules.hpp"
#include "tessera/solver/run_control.hpp"
#include "tessera/solver/step_timings.hpp"

namespace tessera {

class HydroOperator {
 public:
  HydroOperator(std::shared_ptr<const RiemannSolver> riemann, Reconstruction reconstruction,
                VoidControl void_control = {}, std::vector<InflowSpec> inflow = {});

  // Advances density, velocity and internal energy of every particle by dt. Pressure and
  // sound speed are left for the caller to re-evaluate. Throws PhysicsError when a cell's
  // volume would become non-positive.
  void apply(double dt, const Mesh& mesh, const PointPositions& points,
             const CellCoupling& coupling, const Coordinates& coordinates,
             const MaterialTable& materials, Particles& particles);

  // The contact velocity u* (along the face normal, left to right) and pressure p* of every
  // face from the last apply(), as the face's left cell sees them. Only at a free surface
  // (material against void, section 3.5) does the right cell see other values.
  const std::vector<double>& face_velocity() const { return face_velocity_; }
  const std::vector<double>& face_pressure() const { return face_pressure_; }
  // The same as the face's right cell sees them.
  const std::vector<double>& face_velocity_right() const { return face_velocity_right_; }
  // Wall time in each part of apply() so far (solver/step_timings.hpp).
  const HydroTimings& timings() const { return timings_; }
  // 1 where the two sides of the face saw different results: they part.
  const std::vector<std::uint8_t>& face_parted() const { return face_parted_; }

 private:
  void reconstruct(const Mesh& mesh, const CellCoupling& coupling, const Particles& particles);
  void solve_faces(const Mesh& mesh, const PointPositions& points, const CellCoupling& coupling,
                   const Coordinates& coordinates, const MaterialTable& materials,
                   const Particles& particles);
  void update_cells(double dt, const Mesh& mesh, const Coordinates& coordinates,
                    Particles& particles) const;

  std::shared_ptr<const RiemannSolver> riemann_;
  Reconstruction reconstruction_;
  VoidControl void_control_;
  std::vector<InflowSpec> inflow_;  // wall faces on these segments are pistons (section 4.4)
  ReconstructedFields fields_;
  std::vector<double> face_velocity_, face_pressure_;              // left cell's view
  std::vector<double> face_velocity_right_, face_pressure_right_;  // right cell's view
  std::vector<std::uint8_t> face_parted_;
  std::vector<double> tension_limits_;  // per material, for the face rules
  HydroTimings timings_;
  std::vector<std::uint8_t> smooth_velocity_;  // per cell: bit 1 u, bit 2 v smooth (not limited)
};

}  // namespace tessera
