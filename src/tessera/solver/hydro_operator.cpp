#include "tessera/solver/hydro_operator.hpp"

#include <algorithm>
#include <cmath>
#include <span>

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
                          const CellCoupling& coupling, const Coordinates& coordinates,
                          const MaterialTable& materials, Particles& particles) {
  PhaseClock clock;
  reconstruct(mesh, coupling, particles);
  clock.lap(timings_.reconstruction);
  solve_faces(mesh, points, coupling, coordinates, materials, particles);
  clock.lap(timings_.riemann);
  update_cells(dt, mesh, coordinates, particles);
  clock.lap(timings_.update);
}

void HydroOperator::reconstruct(const Mesh& mesh, const CellCoupling& coupling,
                                const Particles& particles) {
  ReconstructedFields& q = fields_;
  extend_to_ghosts(mesh, particles.density, MirrorParity::even, q.density);
  extend_to_ghosts(mesh, particles.pressure, MirrorParity::even, q.pressure);
  extend_to_ghosts(mesh, particles.u, MirrorParity::odd_in_x, q.velocity_x);
  extend_to_ghosts(mesh, particles.v, MirrorParity::odd_in_y, q.velocity_y);
  const auto n = static_cast<long>(mesh.n_cells);
  if (reconstruction_ == Reconstruction::first_order) {
    for (auto* g : {&q.density_gx, &q.density_gy, &q.pressure_gx, &q.pressure_gy, &q.velocity_x_gx,
                    &q.velocity_x_gy, &q.velocity_y_gx, &q.velocity_y_gy})
      g->assign(n, 0.0);
    return;
  }
  coupling.gradients_of(mesh, {{&q.density, &q.density_gx, &q.density_gy},
                               {&q.pressure, &q.pressure_gx, &q.pressure_gy},
                               {&q.velocity_x, &q.velocity_x_gx, &q.velocity_x_gy},
                               {&q.velocity_y, &q.velocity_y_gx, &q.velocity_y_gy}});
  // Which velocity components are smooth in each material cell, from the unlimited gradients
  // (a pass of its own: the limiting below overwrites them). Smoothness is judged only within
  // one material, in a cell welded to three neighbours or more, all of its own material, and
  // to no slip interface or failed particle: beside a crack or at a fragment's edge the
  // neighbours that remain fix no gradient to compare with (a spalled fragment at 2 km/s was
  // flung through the wall without this), and at a material interface the velocity's gradient
  // changes with the stiffness while two lattices meet.
  smooth_velocity_.resize(n);
#pragma omp parallel for schedule(guided)
  for (long c = 0; c < n; ++c) {
    smooth_velocity_[c] = 0;
    if (coupling.gradient.skipped(c) || particles.is_void[c]) continue;
    int welded = 0;
    bool other_material = false;
    for (int k = mesh.cell_face_offset[c]; k < mesh.cell_face_offset[c + 1]; ++k) {
      const int neighbour = coupling.stencil.neighbour[k];
      if (neighbour == static_cast<int>(c)) {  // not coupled: a free surface or a slip interface
        other_material = other_material || coupling.face_kind[mesh.cell_faces[k]] == FaceKind::slip_interface;
        continue;
      }
      ++welded;
      other_material = other_material || particles.material[mesh.particle_of(neighbour)] != particles.material[c];
    }
    if (welded < 3 || other_material) continue;
    const int ci = static_cast<int>(c);
    if (gradient_is_smooth(mesh, coupling.stencil, q.velocity_x_gx, q.velocity_x_gy, ci)) smooth_velocity_[c] |= 1;
    if (gradient_is_smooth(mesh, coupling.stencil, q.velocity_y_gx, q.velocity_y_gy, ci)) smooth_velocity_[c] |= 2;
  }
#pragma omp parallel for schedule(guided)
  for (long c = 0; c < n; ++c) {
    if (coupling.gradient.skipped(c)) continue;  // no gradient to limit (solver/cell_coupling.hpp)
    const int ci = static_cast<int>(c);
    // Round-off levels of each field: relative to the density, to the pressure scale
    // rho c^2 (a cold solid has p = 0), and to the signal speed plus flow speed.
    const double rho = q.density[c], c_sound = particles.sound_speed[c];
    const double noise_rho = kRoundOff * rho;
    const double noise_p = kRoundOff * (std::abs(q.pressure[c]) + rho * c_sound * c_sound);
    const double noise_u = kRoundOff * (c_sound + std::sqrt(q.velocity_x[c] * q.velocity_x[c] + q.velocity_y[c] * q.velocity_y[c]));
    const double psi_rho = barth_jespersen_factor(mesh, coupling.stencil, q.density,
                                                  q.density_gx[c], q.density_gy[c], ci, noise_rho);
    const double psi_p = barth_jespersen_factor(mesh, coupling.stencil, q.pressure,
                                                q.pressure_gx[c], q.pressure_gy[c], ci, noise_p);
    // One factor per velocity component. A shared factor (the smaller of the two) handed the
    // limiting of the transverse velocity, a perturbation at a planar shock, to the streamwise
    // velocity: its gradient then differed from particle to particle along the shock front,
    // which fed the transverse perturbation back (odd-even rows; docs/method.md, "Reconstruction
    // and limiting"; tests/verification/test_strong_shock.cpp).
    // The void (section 3.5) keeps the shared factor and the velocity clip below: its flow only
    // has to hold the free surfaces' cells at their volume, and with the sharper velocity
    // reconstruction a stirred void drifted onto a block at rest until the surface cells'
    // volume error reached 5 % (tests/verification/test_void.cpp holds it below 1 %).
    // In a material a smooth component is not limited. Barth-Jespersen cuts every extremum to
    // first order, smooth or not, and a Cartesian component has ridges wherever the flow turns
    // across an axis: in a converging shell u peaks across the x axis, v across the y axis,
    // which left a four-fold mode in the shell (sigma of eq. 57 0.13 %, 0.0006 % without it;
    // docs/method.md, "Reconstruction and limiting").
    const std::uint8_t smooth = smooth_velocity_[c];
    double psi_u = (smooth & 1) ? 1.0
                                : barth_jespersen_factor(mesh, coupling.stencil, q.velocity_x, q.velocity_x_gx[c],
                                                         q.velocity_x_gy[c], ci, noise_u);
    double psi_v = (smooth & 2) ? 1.0
                                : barth_jespersen_factor(mesh, coupling.stencil, q.velocity_y, q.velocity_y_gx[c],
                                                         q.velocity_y_gy[c], ci, noise_u);
    if (particles.is_void[c]) psi_u = psi_v = std::min(psi_u, psi_v);
    q.density_gx[c] *= psi_rho;
    q.density_gy[c] *= psi_rho;
    q.pressure_gx[c] *= psi_p;
    q.pressure_gy[c] *= psi_p;
    q.velocity_x_gx[c] *= psi_u;
    q.velocity_x_gy[c] *= psi_u;
    q.velocity_y_gx[c] *= psi_v;
    q.velocity_y_gy[c] *= psi_v;
  }
}

void HydroOperator::solve_faces(const Mesh& mesh, const PointPositions& points,
                                const CellCoupling& coupling, const Coordinates& coordinates,
                                const MaterialTable& materials, const Particles& particles) {
  const auto n_faces = static_cast<long>(mesh.n_faces());
  for (auto* a : {&face_velocity_, &face_pressure_, &face_velocity_right_, &face_pressure_right_})
    a->resize(n_faces);
  face_parted_.resize(n_faces);
  tension_limits_.resize(materials.size());
  for (std::size_t m = 0; m < materials.size(); ++m) tension_limits_[m] = materials[m].eos->min_pressure();
  const HydroFaceRules rules(mesh, points, coordinates, materials, particles, fields_, *riemann_,
                             void_control_, tension_limits_);
  // The kinematic void has no hydrodynamics: faces between void cells carry nothing.
  const bool void_has_hydro = void_control_.motion == VoidMotion::paper;
#pragma omp parallel for schedule(guided)
  for (long f = 0; f < n_faces; ++f) {
    const FaceKind kind = coupling.face_kind[f];
    const bool boundary = kind == FaceKind::wall || kind == FaceKind::outflow;
    const bool inert = !void_has_hydro && particles.is_void[mesh.face_left[f]] &&
                       (boundary || particles.is_void[mesh.particle_of(mesh.face_right[f])]);
    FaceSolution s;
    if (inert) {
      s = HydroFaceRules::inert();
    } else {
      switch (kind) {
        case FaceKind::wall: s = rules.wall(f, wall_face_velocity(inflow_, mesh, f)); break;
        case FaceKind::outflow: s = rules.outflow(f); break;
        case FaceKind::interior: s = rules.welded(f, false); break;
        case FaceKind::slip_interface: s = rules.welded(f, true); break;
        case FaceKind::free_surface: s = rules.free_surface(f); break;
      }
    }
    face_velocity_[f] = s.velocity_left;
    face_pressure_[f] = s.pressure_left;
    face_velocity_right_[f] = s.velocity_right;
    face_pressure_right_[f] = s.pressure_right;
    face_parted_[f] = s.parted ? 1 : 0;
  }
}

void HydroOperator::update_cells(double dt, const Mesh& mesh, const Coordinates& coordinates,
                                 Particles& particles) const {
  const auto n = static_cast<long>(mesh.n_cells);
  const std::span<const double> area = coordinates.face_area(mesh);
  const bool sources = coordinates.has_momentum_sources();
  const bool void_has_hydro = void_control_.motion == VoidMotion::paper;
  long bad_cell = -1;
#pragma omp parallel for schedule(guided) reduction(max : bad_cell)
  for (long c = 0; c < n; ++c) {
    if (!void_has_hydro && particles.is_void[c]) continue;
    double volume_rate = 0.0, force_x = 0.0, force_y = 0.0, power = 0.0;
    for (int k = mesh.cell_face_offset[c]; k < mesh.cell_face_offset[c + 1]; ++k) {
      const int f = mesh.cell_faces[k];
      const bool is_left = mesh.face_left[f] == static_cast<int>(c);
      const double sign = is_left ? 1.0 : -1.0;
      const double s_k = area[f];
      // This cell's view of the face: the same u*, p* for both sides except at free surfaces.
      const double u_out = sign * (is_left ? face_velocity_[f] : face_velocity_right_[f]);
      const double p_star = is_left ? face_pressure_[f] : face_pressure_right_[f];
      volume_rate += u_out * s_k;
      force_x -= p_star * sign * mesh.face_normal_x[f] * s_k;
      force_y -= p_star * sign * mesh.face_normal_y[f] * s_k;
      power -= p_star * u_out * s_k;
    }
    if (sources)
      coordinates.pressure_source(mesh, static_cast<int>(c), particles.pressure[c], force_x, force_y);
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
