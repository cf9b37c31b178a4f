#pragma once
// The hydro step's rule for each kind of face (FaceKind, solver/cell_coupling.hpp): from the
// reconstructed states of a face's two sides to the contact velocity u* (along the face normal,
// left to right) and pressure p* that each side sees (paper section 3.3; docs/method.md,
// "Boundaries", "Tension limits: faces part", "Void particles").
#include <cstddef>
#include <span>
#include <vector>

#include "tessera/core/particles.hpp"
#include "tessera/material/material.hpp"
#include "tessera/mesh/coordinates.hpp"
#include "tessera/mesh/geometry.hpp"
#include "tessera/mesh/mesh.hpp"
#include "tessera/riemann/riemann_solver.hpp"
#include "tessera/solver/run_control.hpp"

namespace tessera {

// Primitive fields at all points (cells then ghosts) and their limited gradients (per cell).
struct ReconstructedFields {
  std::vector<double> density, pressure, velocity_x, velocity_y;
  std::vector<double> density_gx, density_gy, pressure_gx, pressure_gy;
  std::vector<double> velocity_x_gx, velocity_x_gy, velocity_y_gx, velocity_y_gy;
};

// What the two sides of a face see. `parted`: the two sides move apart, each with its own
// velocity, and nothing but the pressures shown crosses the face (the deviatoric operator then
// carries no traction across it either).
struct FaceSolution {
  double velocity_left = 0.0, pressure_left = 0.0;
  double velocity_right = 0.0, pressure_right = 0.0;
  bool parted = false;
};

class HydroFaceRules {
 public:
  HydroFaceRules(const Mesh& mesh, const PointPositions& points, const Coordinates& coordinates,
                 const MaterialTable& materials, const Particles& particles,
                 const ReconstructedFields& fields, const RiemannSolver& riemann,
                 const VoidControl& void_control, std::span<const double> tension_limits);

  // A reflective wall, or an inflow aperture's piston, moving at wall_velocity along n: the
  // mirror image of the cell's state, so u* = wall_velocity (section 4.4).
  FaceSolution wall(std::size_t f, double wall_velocity) const;
  // A transmissive side: the cell's own state beyond it, so u* = u_n and p* = p.
  FaceSolution outflow(std::size_t f) const;
  // Two cells welded together (or across a periodic seam), or a frictionless interface
  // (`slip`): one Riemann problem; below the tension limit (0 on a slip interface) the two
  // sides part, each with its own normal velocity at p* = 0.
  FaceSolution welded(std::size_t f, bool slip) const;
  // Material against void (section 3.5): the material sees p* = 0 and its own velocity; with
  // the paper's hydrodynamic void the void sees a piston (eqs 47-48).
  FaceSolution free_surface(std::size_t f) const;
  // A face of the kinematic void's: it carries nothing.
  static FaceSolution inert() { return {0.0, 0.0, 0.0, 0.0, true}; }

 private:
  RiemannSide reconstructed(std::size_t f, int c) const;
  RiemannSide centred(std::size_t f, int c) const;
  void clip(RiemannSide& face, const RiemannSide& own, const RiemannSide& other, int c) const;
  RiemannSide piston_image(const RiemannSide& void_side, const RiemannSide& material_side,
                           int material_cell, double toward_material) const;
  double tension_limit(int c) const;

  const Mesh& mesh_;
  const PointPositions& points_;
  std::span<const double> cell_volume_;
  const MaterialTable& materials_;
  const Particles& particles_;
  const ReconstructedFields& fields_;
  const RiemannSolver& riemann_;
  const VoidControl& void_control_;
  std::span<const double> tension_limits_;  // per material: its EOS's min_pressure()
};

}  // namespace tessera
