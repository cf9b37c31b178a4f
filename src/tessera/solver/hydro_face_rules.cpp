#include "tessera/solver/hydro_face_rules.hpp"

#include <algorithm>
#include <cmath>

namespace tessera {

namespace {

// The face value reconstructed from one side may not pass the mean of the two cell values:
// the reconstructions of the two sides never cross (our addition to the limiter;
// docs/method.md). Applied to density and pressure; to the normal velocity only between void
// cells (see HydroOperator::reconstruct()). Inside a shock front the velocity clip set both
// sides of the faces across the shock to the mean of the two cells, row by row, and a
// row-to-row (odd-even) transverse perturbation grew at the front: Toro's test 3 on a square
// lattice reached |v| = 3.7 % of u* with it and stays at round-off (6e-7 u*) without it
// (tests/verification/test_strong_shock.cpp, docs/method.md).
double clip_to_own_half(double face_value, double own, double other) {
  const double mean = 0.5 * (own + other);
  return std::clamp(face_value, std::min(own, mean), std::max(own, mean));
}

}  // namespace

HydroFaceRules::HydroFaceRules(const Mesh& mesh, const PointPositions& points,
                               const Coordinates& coordinates, const MaterialTable& materials,
                               const Particles& particles, const ReconstructedFields& fields,
                               const RiemannSolver& riemann, const VoidControl& void_control,
                               std::span<const double> tension_limits)
    : mesh_(mesh),
      points_(points),
      cell_volume_(coordinates.cell_volume(mesh)),
      materials_(materials),
      particles_(particles),
      fields_(fields),
      riemann_(riemann),
      void_control_(void_control),
      tension_limits_(tension_limits) {}

// The state of point c (a cell, or the image of a cell across a periodic seam) extrapolated to
// the midpoint of face f: its values at c, its particle's gradients (a translation leaves them
// as they are).
RiemannSide HydroFaceRules::reconstructed(std::size_t f, int c) const {
  const ReconstructedFields& q = fields_;
  const int s = mesh_.particle_of(c);
  const double dx = mesh_.face_mid_x[f] - points_.x[c], dy = mesh_.face_mid_y[f] - points_.y[c];
  const double u = q.velocity_x[c] + q.velocity_x_gx[s] * dx + q.velocity_x_gy[s] * dy;
  const double v = q.velocity_y[c] + q.velocity_y_gx[s] * dx + q.velocity_y_gy[s] * dy;
  const Material& material = materials_[particles_.material[s]];
  return RiemannSide{q.density[c] + q.density_gx[s] * dx + q.density_gy[s] * dy,
                     q.pressure[c] + q.pressure_gx[s] * dx + q.pressure_gy[s] * dy,
                     u * mesh_.face_normal_x[f] + v * mesh_.face_normal_y[f],
                     particles_.sound_speed[s], material.hugoniot_slope};
}

// The cell-centre values of point c, for the clip.
RiemannSide HydroFaceRules::centred(std::size_t f, int c) const {
  const ReconstructedFields& q = fields_;
  return RiemannSide{q.density[c], q.pressure[c],
                     q.velocity_x[c] * mesh_.face_normal_x[f] + q.velocity_y[c] * mesh_.face_normal_y[f],
                     0.0, 0.0};
}

void HydroFaceRules::clip(RiemannSide& face, const RiemannSide& own, const RiemannSide& other,
                          int c) const {
  face.density = clip_to_own_half(face.density, own.density, other.density);
  face.pressure = clip_to_own_half(face.pressure, own.pressure, other.pressure);
  if (particles_.is_void[mesh_.particle_of(c)])
    face.normal_velocity = clip_to_own_half(face.normal_velocity, own.normal_velocity, other.normal_velocity);
}

// Section 3.5, criterion (iii): the void cell at a material face sees a piston moving with the
// material's normal velocity plus dU = H V_ERR, eqs (47)-(48); "toward the material" is +n
// when the material is on the right of the face, -n when on the left.
RiemannSide HydroFaceRules::piston_image(const RiemannSide& void_side,
                                         const RiemannSide& material_side, int material_cell,
                                         double toward_material) const {
  const double volume_error = (cell_volume_[material_cell] - particles_.volume(material_cell)) /
                              particles_.volume(material_cell);
  const double gain =
      void_control_.gain * std::sqrt(mesh_.cell_area[material_cell]) / void_control_.flow_time;
  const double piston = material_side.normal_velocity + toward_material * gain * volume_error;
  RiemannSide image = void_side;  // eq. (47): rho and p of the void, mirrored velocity
  image.normal_velocity = 2.0 * piston - void_side.normal_velocity;
  return image;
}

double HydroFaceRules::tension_limit(int c) const {
  return tension_limits_[particles_.material[mesh_.particle_of(c)]];
}

FaceSolution HydroFaceRules::wall(std::size_t f, double wall_velocity) const {
  // The mirror image seen from a wall moving at w along n: u_n -> 2 w - u_n, so u* = w.
  const int l = mesh_.face_left[f];
  RiemannSide left = reconstructed(f, l);
  const RiemannSide left_centre = centred(f, l);
  RiemannSide mirror_centre = left_centre;
  mirror_centre.normal_velocity = 2.0 * wall_velocity - left_centre.normal_velocity;
  clip(left, left_centre, mirror_centre, l);
  RiemannSide right = left;
  right.normal_velocity = 2.0 * wall_velocity - left.normal_velocity;
  const RiemannSolution star = riemann_.solve(left, right);
  const double pressure = std::max(tension_limit(l), star.pressure);
  return {wall_velocity, pressure, wall_velocity, pressure, false};
}

FaceSolution HydroFaceRules::outflow(std::size_t f) const {
  // Beyond the side lies the cell's own state, at first order (its state clipped against
  // itself): the Riemann problem of two equal states (docs/method.md, "Boundaries").
  const int l = mesh_.face_left[f];
  RiemannSide left = reconstructed(f, l);
  const RiemannSide left_centre = centred(f, l);
  clip(left, left_centre, left_centre, l);
  const double pressure = std::max(tension_limit(l), left.pressure);
  return {left.normal_velocity, pressure, left.normal_velocity, pressure, false};
}

FaceSolution HydroFaceRules::welded(std::size_t f, bool slip) const {
  const int l = mesh_.face_left[f], r = mesh_.face_right[f];
  RiemannSide left = reconstructed(f, l), right = reconstructed(f, r);
  const RiemannSide left_centre = centred(f, l), right_centre = centred(f, r);
  clip(left, left_centre, right_centre, l);
  clip(right, right_centre, left_centre, r);
  const RiemannSolution star = riemann_.solve(left, right);
  // A frictionless interface carries no tension (section 4.3), and no face carries more than
  // the larger of its two materials' tension limits: beyond it the two sides part like free
  // surfaces, each moving with its own velocity at p* = 0 (docs/method.md).
  const double parting_pressure = slip ? 0.0 : std::max(tension_limit(l), tension_limit(r));
  if (star.pressure < parting_pressure)
    return {left.normal_velocity, 0.0, right.normal_velocity, 0.0, true};
  return {star.velocity, star.pressure, star.velocity, star.pressure, false};
}

FaceSolution HydroFaceRules::free_surface(std::size_t f) const {
  // Neither side sees the other's reconstruction.
  const int l = mesh_.face_left[f], r = mesh_.face_right[f];
  const RiemannSide left = reconstructed(f, l), right = reconstructed(f, r);
  const bool void_on_left = particles_.is_void[l] != 0;
  // Criterion (ii): the material sees zero pressure and moves with its own velocity.
  const double material_velocity = (void_on_left ? right : left).normal_velocity;
  if (void_control_.motion != VoidMotion::paper)
    // The kinematic void moves by itself (solver/void_motion.hpp): only the material matters.
    return {material_velocity, 0.0, material_velocity, 0.0, true};
  if (void_on_left) {
    const RiemannSolution star =
        riemann_.solve(left, piston_image(left, right, mesh_.particle_of(r), +1.0));
    return {star.velocity, std::max(tension_limit(l), star.pressure), material_velocity, 0.0, true};
  }
  const RiemannSolution star = riemann_.solve(piston_image(right, left, l, -1.0), right);
  return {material_velocity, 0.0, star.velocity, std::max(tension_limit(r), star.pressure), true};
}

}  // namespace tessera
