#include "tessera/solver/hydro_operator.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "tessera/core/error.hpp"
#include "tessera/numerics/barth_jespersen.hpp"
#include "tessera/numerics/ghost_values.hpp"
#include "tessera/solver/inflow_aperture.hpp"

namespace tessera {

namespace {
// Changes below this fraction of a field's scale are round-off for the limiter.
constexpr double kRoundOff = 1e-10;
}  // namespace

HydroOperator::HydroOperator(std::shared_ptr<const RiemannSolver> riemann,
                             Reconstruction reconstruction, VoidControl void_control,
                             std::vector<InflowSpec> inflow)
    : riemann_(std::move(riemann)),
      reconstruction_(reconstruction),
      void_control_(void_control),
      inflow_(std::move(inflow)) {}

void HydroOperator::apply(double dt, const Mesh& mesh, const PointPositions& points,
                          const CellCoupling& coupling, const MaterialTable& materials,
                          Particles& particles) {
  reconstruct(mesh, coupling, particles);
  solve_faces(mesh, points, coupling, materials, particles);
  update_cells(dt, mesh, particles);
}

void HydroOperator::reconstruct(const Mesh& mesh, const CellCoupling& coupling,
                                const Particles& particles) {
  extend_to_ghosts(mesh, particles.density, MirrorParity::even, density_);
  extend_to_ghosts(mesh, particles.pressure, MirrorParity::even, pressure_);
  extend_to_ghosts(mesh, particles.u, MirrorParity::odd_in_x, velocity_x_);
  extend_to_ghosts(mesh, particles.v, MirrorParity::odd_in_y, velocity_y_);
  const auto n = static_cast<long>(mesh.n_cells);
  if (reconstruction_ == Reconstruction::first_order) {
    for (auto* g : {&density_gx_, &density_gy_, &pressure_gx_, &pressure_gy_, &velocity_x_gx_,
                    &velocity_x_gy_, &velocity_y_gx_, &velocity_y_gy_})
      g->assign(n, 0.0);
    return;
  }
  coupling.gradient_of(mesh, density_, density_gx_, density_gy_);
  coupling.gradient_of(mesh, pressure_, pressure_gx_, pressure_gy_);
  coupling.gradient_of(mesh, velocity_x_, velocity_x_gx_, velocity_x_gy_);
  coupling.gradient_of(mesh, velocity_y_, velocity_y_gx_, velocity_y_gy_);
#pragma omp parallel for schedule(static)
  for (long c = 0; c < n; ++c) {
    const int ci = static_cast<int>(c);
    // Round-off levels of each field: relative to the density, to the pressure scale
    // rho c^2 (a cold solid has p = 0), and to the signal speed plus flow speed.
    const double rho = density_[c], c_sound = particles.sound_speed[c];
    const double noise_rho = kRoundOff * rho;
    const double noise_p = kRoundOff * (std::abs(pressure_[c]) + rho * c_sound * c_sound);
    const double noise_u = kRoundOff * (c_sound + std::hypot(velocity_x_[c], velocity_y_[c]));
    const double psi_rho = barth_jespersen_factor(mesh, coupling.stencil, density_,
                                                  density_gx_[c], density_gy_[c], ci, noise_rho);
    const double psi_p = barth_jespersen_factor(mesh, coupling.stencil, pressure_,
                                                pressure_gx_[c], pressure_gy_[c], ci, noise_p);
    // One factor per velocity component. A shared factor (the smaller of the two) handed the
    // limiting of the transverse velocity, a perturbation at a planar shock, to the streamwise
    // velocity: its gradient then differed from particle to particle along the shock front,
    // which fed the transverse perturbation back (odd-even rows; docs/method.md, "Reconstruction
    // and limiting"; tests/verification/test_strong_shock.cpp).
    // The void (section 3.5) keeps the shared factor and the velocity clip below: its flow only
    // has to hold the free surfaces' cells at their volume, and with the sharper velocity
    // reconstruction a stirred void drifted onto a block at rest until the surface cells'
    // volume error reached 5 % (tests/verification/test_void.cpp holds it below 1 %).
    double psi_u = barth_jespersen_factor(mesh, coupling.stencil, velocity_x_, velocity_x_gx_[c],
                                          velocity_x_gy_[c], ci, noise_u);
    double psi_v = barth_jespersen_factor(mesh, coupling.stencil, velocity_y_, velocity_y_gx_[c],
                                          velocity_y_gy_[c], ci, noise_u);
    if (particles.is_void[c]) psi_u = psi_v = std::min(psi_u, psi_v);
    density_gx_[c] *= psi_rho;
    density_gy_[c] *= psi_rho;
    pressure_gx_[c] *= psi_p;
    pressure_gy_[c] *= psi_p;
    velocity_x_gx_[c] *= psi_u;
    velocity_x_gy_[c] *= psi_u;
    velocity_y_gx_[c] *= psi_v;
    velocity_y_gy_[c] *= psi_v;
  }
}

namespace {

// The face value reconstructed from one side may not pass the mean of the two cell values:
// the reconstructions of the two sides never cross (our addition to the limiter;
// docs/method.md). Applied to density and pressure; to the normal velocity only between void
// cells (see reconstruct()). Inside a shock front the velocity clip set both sides of the faces
// across the shock to the mean of the two cells, row by row, and a row-to-row (odd-even)
// transverse perturbation grew at the front: Toro's test 3 on a square lattice reached
// |v| = 3.7 % of u* with it and stays at round-off (6e-7 u*) without it
// (tests/verification/test_strong_shock.cpp, docs/method.md).
double clip_to_own_half(double face_value, double own, double other) {
  const double mean = 0.5 * (own + other);
  return std::clamp(face_value, std::min(own, mean), std::max(own, mean));
}

}  // namespace

void HydroOperator::solve_faces(const Mesh& mesh, const PointPositions& points,
                                const CellCoupling& coupling, const MaterialTable& materials,
                                const Particles& particles) {
  const auto n_faces = static_cast<long>(mesh.n_faces());
  for (auto* a : {&face_velocity_, &face_pressure_, &face_velocity_right_, &face_pressure_right_})
    a->resize(n_faces);
  face_parted_.resize(n_faces);
  const RiemannSolver& riemann = *riemann_;
  // The state of point c (a cell, or the image of a cell across a periodic seam) extrapolated
  // to the midpoint of face f: its values at c, its particle's gradients (a translation leaves
  // them as they are).
  auto side = [&](long f, int c) {
    const int s = mesh.particle_of(c);
    const double dx = mesh.face_mid_x[f] - points.x[c], dy = mesh.face_mid_y[f] - points.y[c];
    const double u = velocity_x_[c] + velocity_x_gx_[s] * dx + velocity_x_gy_[s] * dy;
    const double v = velocity_y_[c] + velocity_y_gx_[s] * dx + velocity_y_gy_[s] * dy;
    const Material& material = materials[particles.material[s]];
    return RiemannSide{density_[c] + density_gx_[s] * dx + density_gy_[s] * dy,
                       pressure_[c] + pressure_gx_[s] * dx + pressure_gy_[s] * dy,
                       u * mesh.face_normal_x[f] + v * mesh.face_normal_y[f],
                       particles.sound_speed[s], material.hugoniot_slope};
  };
  auto centre = [&](long f, int c) {
    return RiemannSide{density_[c], pressure_[c],
                       velocity_x_[c] * mesh.face_normal_x[f] + velocity_y_[c] * mesh.face_normal_y[f],
                       0.0, 0.0};
  };
  auto clip = [&](RiemannSide& face, const RiemannSide& own, const RiemannSide& other, int c) {
    face.density = clip_to_own_half(face.density, own.density, other.density);
    face.pressure = clip_to_own_half(face.pressure, own.pressure, other.pressure);
    if (particles.is_void[mesh.particle_of(c)])
      face.normal_velocity =
          clip_to_own_half(face.normal_velocity, own.normal_velocity, other.normal_velocity);
  };
  // Section 3.5, criterion (iii): the void cell at a material face sees a piston moving with
  // the material's normal velocity plus dU = H V_ERR, eqs (47)-(48); "toward the material" is
  // +n when the material is on the right of the face, -n when on the left.
  auto piston_state = [&](const RiemannSide& void_side, const RiemannSide& material_side,
                          int material_cell, double toward_material) {
    const double volume_error =
        (mesh.cell_area[material_cell] - particles.volume(material_cell)) / particles.volume(material_cell);
    const double gain = void_control_.gain * std::sqrt(mesh.cell_area[material_cell]) / void_control_.flow_time;
    const double piston = material_side.normal_velocity + toward_material * gain * volume_error;
    RiemannSide image = void_side;  // eq. (47): rho and p of the void, mirrored velocity
    image.normal_velocity = 2.0 * piston - void_side.normal_velocity;
    return image;
  };
  // The kinematic void has no hydrodynamics: faces between void cells carry nothing.
  const bool void_has_hydro = void_control_.motion == VoidMotion::paper;
#pragma omp parallel for schedule(static)
  for (long f = 0; f < n_faces; ++f) {
    const int l = mesh.face_left[f];
    const FaceKind kind = coupling.face_kind[f];
    const bool boundary = kind == FaceKind::wall || kind == FaceKind::outflow;
    if (!void_has_hydro && particles.is_void[l] &&
        (boundary || particles.is_void[mesh.particle_of(mesh.face_right[f])])) {
      face_velocity_[f] = face_velocity_right_[f] = 0.0;
      face_pressure_[f] = face_pressure_right_[f] = 0.0;
      face_parted_[f] = 1;
      continue;
    }
    RiemannSide left = side(f, l);
    const RiemannSide left_centre = centre(f, l);
    const double left_tension_limit = materials[particles.material[l]].eos->min_pressure();
    if (kind == FaceKind::outflow) {
      // Transmissive: beyond the side lies the cell's own state, at first order (the clip to
      // the own half of a state against itself), so u* = u_n and p* = p (docs/method.md,
      // "Boundaries").
      clip(left, left_centre, left_centre, l);
      face_velocity_[f] = face_velocity_right_[f] = left.normal_velocity;
      face_pressure_[f] = face_pressure_right_[f] = std::max(left_tension_limit, left.pressure);
      face_parted_[f] = 0;
      continue;
    }
    if (kind == FaceKind::wall) {
      // The mirror image seen from a wall moving at w along n: u_n -> 2 w - u_n, so u* = w.
      // w = 0 on a reflective wall; an inflow aperture is a piston (section 4.4).
      const double wall_velocity = wall_face_velocity(inflow_, mesh, f);
      RiemannSide mirror_centre = left_centre;
      mirror_centre.normal_velocity = 2.0 * wall_velocity - left_centre.normal_velocity;
      clip(left, left_centre, mirror_centre, l);
      RiemannSide right = left;
      right.normal_velocity = 2.0 * wall_velocity - left.normal_velocity;
      const RiemannSolution star = riemann.solve(left, right);
      face_velocity_[f] = face_velocity_right_[f] = wall_velocity;
      face_pressure_[f] = face_pressure_right_[f] = std::max(left_tension_limit, star.pressure);
      face_parted_[f] = 0;
      continue;
    }
    const int r = mesh.face_right[f];  // a cell, or a cell's image across a periodic seam
    const int r_particle = mesh.particle_of(r);
    RiemannSide right = side(f, r);
    const RiemannSide right_centre = centre(f, r);
    const double right_tension_limit = materials[particles.material[r_particle]].eos->min_pressure();
    if (kind != FaceKind::free_surface) {
      clip(left, left_centre, right_centre, l);
      clip(right, right_centre, left_centre, r);
      const RiemannSolution star = riemann.solve(left, right);
      // A frictionless interface carries no tension (section 4.3), and no face carries more
      // than the larger of its two materials' tension limits: beyond it the two sides part
      // like free surfaces, each moving with its own velocity at p* = 0 (docs/method.md).
      const double tension_limit = std::max(left_tension_limit, right_tension_limit);
      const double parting_pressure = kind == FaceKind::slip_interface ? 0.0 : tension_limit;
      if (star.pressure < parting_pressure) {
        face_velocity_[f] = left.normal_velocity;
        face_velocity_right_[f] = right.normal_velocity;
        face_pressure_[f] = face_pressure_right_[f] = 0.0;
        face_parted_[f] = 1;
        continue;
      }
      face_parted_[f] = 0;
      face_velocity_[f] = face_velocity_right_[f] = star.velocity;
      face_pressure_[f] = face_pressure_right_[f] = star.pressure;
      continue;
    }
    // A free surface: material on one side, void on the other (section 3.5). Neither side
    // sees the other's reconstruction.
    face_parted_[f] = 1;
    const bool void_on_left = particles.is_void[l] != 0;
    const RiemannSide& material_side = void_on_left ? right : left;
    // Criterion (ii): the material sees zero pressure and moves with its own velocity.
    const double material_velocity = material_side.normal_velocity;
    if (!void_has_hydro) {
      // The kinematic void moves by itself (solver/void_motion.hpp); only the material side
      // of the face matters.
      face_velocity_[f] = face_velocity_right_[f] = material_velocity;
      face_pressure_[f] = face_pressure_right_[f] = 0.0;
    } else if (void_on_left) {
      const RiemannSolution star =
          riemann.solve(left, piston_state(left, right, r_particle, +1.0));
      face_velocity_[f] = star.velocity;
      face_pressure_[f] = std::max(left_tension_limit, star.pressure);
      face_velocity_right_[f] = material_velocity;
      face_pressure_right_[f] = 0.0;
    } else {
      const RiemannSolution star =
          riemann.solve(piston_state(right, left, l, -1.0), right);
      face_velocity_[f] = material_velocity;
      face_pressure_[f] = 0.0;
      face_velocity_right_[f] = star.velocity;
      face_pressure_right_[f] = std::max(right_tension_limit, star.pressure);
    }
  }
}

void HydroOperator::update_cells(double dt, const Mesh& mesh, Particles& particles) const {
  const auto n = static_cast<long>(mesh.n_cells);
  const bool void_has_hydro = void_control_.motion == VoidMotion::paper;
  long bad_cell = -1;
#pragma omp parallel for schedule(static) reduction(max : bad_cell)
  for (long c = 0; c < n; ++c) {
    if (!void_has_hydro && particles.is_void[c]) continue;
    double volume_rate = 0.0, force_x = 0.0, force_y = 0.0, power = 0.0;
    for (int k = mesh.cell_face_offset[c]; k < mesh.cell_face_offset[c + 1]; ++k) {
      const int f = mesh.cell_faces[k];
      const bool is_left = mesh.face_left[f] == static_cast<int>(c);
      const double sign = is_left ? 1.0 : -1.0;
      const double length = mesh.face_length[f];
      // This cell's view of the face: the same u*, p* for both sides except at free surfaces.
      const double u_out = sign * (is_left ? face_velocity_[f] : face_velocity_right_[f]);
      const double p_star = is_left ? face_pressure_[f] : face_pressure_right_[f];
      volume_rate += u_out * length;
      force_x -= p_star * sign * mesh.face_normal_x[f] * length;
      force_y -= p_star * sign * mesh.face_normal_y[f] * length;
      power -= p_star * u_out * length;
    }
    const double m = particles.mass[c];
    const double u = particles.u[c], v = particles.v[c];
    const double total_energy = particles.internal_energy[c] + 0.5 * (u * u + v * v);
    const double volume = m / particles.density[c] + dt * volume_rate;  // eq. (29)
    if (!(volume > 0.0)) {
      bad_cell = std::max(bad_cell, c);
      continue;
    }
    const double u_new = u + dt * force_x / m;
    const double v_new = v + dt * force_y / m;
    const double total_energy_new = total_energy + dt * power / m;
    particles.density[c] = m / volume;  // eq. (28)
    particles.u[c] = u_new;
    particles.v[c] = v_new;
    particles.internal_energy[c] = total_energy_new - 0.5 * (u_new * u_new + v_new * v_new);
  }
  if (bad_cell >= 0)
    throw PhysicsError(fmt::format(
        "the volume of {} {} (material index {}) at ({:.6g}, {:.6g}) m became non-positive "
        "in the hydro step: a crushed cell, the step too large for the flow there (lower "
        "run.cfl, or refine the lattice where the material is squeezed)",
        particles.is_void[bad_cell] ? "void particle" : "particle", bad_cell,
        particles.material[bad_cell], particles.x[bad_cell], particles.y[bad_cell]));
}

}  // namespace tessera
