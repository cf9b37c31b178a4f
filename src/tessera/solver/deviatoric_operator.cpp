#include "tessera/solver/deviatoric_operator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>

#include "tessera/numerics/ghost_values.hpp"
#include "tessera/strength/stress_rotation.hpp"
#include "tessera/strength/yield_criterion.hpp"

namespace tessera {

namespace {

// Void and failed (spalled) particles carry no deviatoric stress.
bool has_strength(const MaterialTable& materials, const Particles& particles, long i) {
  return !particles.is_void[i] && !particles.failed[i] && materials[particles.material[i]].has_strength();
}

// The equivalent (von Mises) rate of the deviatoric strain rate, sqrt(2/3 e:e), with the
// out-of-plane rate of the geometry in the volumetric part (eq. 32).
double equivalent_strain_rate(double u_x, double u_y, double v_x, double v_y, double volumetric) {
  const double out_of_plane = volumetric - (u_x + v_y);  // 0 in plane strain
  const double e_xx = u_x - volumetric / 3.0, e_yy = v_y - volumetric / 3.0;
  const double e_zz = out_of_plane - volumetric / 3.0, e_xy = 0.5 * (u_y + v_x);
  return std::sqrt(2.0 / 3.0 * (e_xx * e_xx + e_yy * e_yy + e_zz * e_zz + 2.0 * e_xy * e_xy));
}

// What a strength model may ask of particle i: its thermodynamic state, plastic strain, the
// strain rate of the step and its temperature (NaN without a specific heat).
StrengthState strength_state(const Material& material, const Particles& p, long i,
                             double strain_rate) {
  return {p.density[i], p.pressure[i], p.internal_energy[i], p.plastic_strain[i], strain_rate,
          material.temperature ? material.temperature_of(p.density[i], p.internal_energy[i])
                               : std::numeric_limits<double>::quiet_NaN()};
}

// Hooke's law for the deviator (eq. 24) over dt plus the rotation correction delta (eqs 31,
// 42). delta is already an increment over the step and is added once (docs/method.md,
// "Strength"). `volumetric` is eq. (32)'s rate, with the geometry's out-of-plane part
// (mesh/coordinates.hpp).
StressIncrement elastic_increment(double dt, double mu, double u_x, double u_y, double v_x,
                                  double v_y, double volumetric, double s_xx, double s_yy,
                                  double s_xy) {
  const StressIncrement delta =
      rotation_correction(s_xx, s_yy, s_xy, 0.5 * (v_x - u_y) * dt);       // eq. (35)
  return {2.0 * mu * (u_x - volumetric / 3.0) * dt + delta.xx,
          2.0 * mu * (v_y - volumetric / 3.0) * dt + delta.yy,
          mu * (u_y + v_x) * dt + delta.xy};
}

// The deviatoric stress beyond a wall: the mirror image R s R of the cell's stress s = (s_xx,
// s_yy, s_xy), R = I - 2 n n^T.
void mirrored_stress(double nx, double ny, const double s[3], double out[3]) {
  const double a = 1.0 - 2.0 * nx * nx, b = -2.0 * nx * ny, d = 1.0 - 2.0 * ny * ny;
  out[0] = a * a * s[0] + 2.0 * a * b * s[2] + b * b * s[1];
  out[1] = b * b * s[0] + 2.0 * b * d * s[2] + d * d * s[1];
  out[2] = a * b * s[0] + (a * d + b * b) * s[2] + b * d * s[1];
}

// Across a frictionless interface (section 4.3): no shear, and only compression.
void slip_traction(double nx, double ny, double& tau_x, double& tau_y) {
  const double s_nn = std::min(0.0, tau_x * nx + tau_y * ny);
  tau_x = s_nn * nx;
  tau_y = s_nn * ny;
}

}  // namespace

void DeviatoricOperator::apply(double dt, const Mesh& mesh, const PointPositions& points,
                               const CellCoupling& coupling, const Coordinates& coordinates,
                               const MaterialTable& materials,
                               const std::vector<double>& face_velocity,
                               const std::vector<std::uint8_t>& face_parted, Particles& particles) {
  PhaseClock clock;
  velocity_gradient(mesh, coupling, particles, hydro_gradient_);  // of u~
  clock.lap(timings_.gradients);
  predict_stress(dt, coordinates, materials, particles);          // stage 1
  clock.lap(timings_.predictor);
  strength_flux(dt, mesh, points, coupling, coordinates, face_velocity, face_parted,
                particles);                                       // stage 2
  clock.lap(timings_.flux);
  velocity_gradient(mesh, coupling, particles, final_gradient_);  // of u^{n+1}
  clock.lap(timings_.gradients);
  final_stress(dt, coordinates, materials, particles);            // stage 3
  clock.lap(timings_.corrector);
}

// Least-squares velocity gradients over coupled neighbours (eq. 32's "plane fitted to the
// neighbours' velocities, weighted by S_k").
void DeviatoricOperator::velocity_gradient(const Mesh& mesh, const CellCoupling& coupling,
                                           const Particles& particles, VelocityGradient& out) {
  extend_to_ghosts(mesh, particles.u, MirrorParity::odd_in_x, velocity_x_);
  extend_to_ghosts(mesh, particles.v, MirrorParity::odd_in_y, velocity_y_);
  coupling.gradients_of(mesh, {{&velocity_x_, &out.u_x, &out.u_y}, {&velocity_y_, &out.v_x, &out.v_y}});
}

// Stage 1, eq. (31): s_bar = s^n + 2 mu (eps_dot - eps_dot_vol / 3) dt + delta.
void DeviatoricOperator::predict_stress(double dt, const Coordinates& coordinates,
                                        const MaterialTable& materials,
                                        const Particles& particles) {
  const auto n = static_cast<long>(particles.size());
  shear_modulus_.resize(n);
  predicted_xx_.resize(n);
  predicted_yy_.resize(n);
  predicted_xy_.resize(n);
  const VelocityGradient& g = hydro_gradient_;
#pragma omp parallel for schedule(guided)
  for (long i = 0; i < n; ++i) {
    if (!has_strength(materials, particles, i)) {
      shear_modulus_[i] = predicted_xx_[i] = predicted_yy_[i] = predicted_xy_[i] = 0.0;
      continue;
    }
    const Material& material = materials[particles.material[i]];
    const double volumetric = coordinates.volumetric_strain_rate(static_cast<int>(i), g.u_x[i], g.v_y[i]);
    const StrengthState state = strength_state(
        material, particles, i, equivalent_strain_rate(g.u_x[i], g.u_y[i], g.v_x[i], g.v_y[i], volumetric));
    const double mu = material.strength->shear_modulus(state);
    shear_modulus_[i] = mu;
    const double s_xx = particles.deviatoric_xx[i], s_yy = particles.deviatoric_yy[i];
    const double s_xy = particles.deviatoric_xy[i];
    const StressIncrement d = elastic_increment(dt, mu, g.u_x[i], g.u_y[i], g.v_x[i], g.v_y[i],
                                                volumetric, s_xx, s_yy, s_xy);
    double xx = s_xx + d.xx, yy = s_yy + d.yy, xy = s_xy + d.xy;
    // The flux must not see a stress the material cannot carry: the prediction is returned
    // onto the yield surface too (docs/method.md: without this a steadily flowing shell feels
    // 2 G eps_dot dt above yield and stops 10 % short).
    radial_return(material.yield_criterion, material.strength->yield_stress(state), mu, xx, yy, xy);
    predicted_xx_[i] = xx;
    predicted_yy_[i] = yy;
    predicted_xy_[i] = xy;
  }
}

// Stage 2, eqs (36)-(41).
void DeviatoricOperator::strength_flux(double dt, const Mesh& mesh, const PointPositions& points,
                                       const CellCoupling& coupling, const Coordinates& coordinates,
                                       const std::vector<double>& face_velocity,
                                       const std::vector<std::uint8_t>& face_parted,
                                       Particles& particles) {
  // The predicted stress at the ghosts: R s R beyond a wall (s_xy changes sign once per
  // mirror), the source's own stress beyond an outflow or a periodic seam.
  std::vector<double>* components[3] = {&predicted_xx_, &predicted_yy_, &predicted_xy_};
  const MirrorParity parity[3] = {MirrorParity::even, MirrorParity::even, MirrorParity::odd_in_each};
  std::vector<double>* gx[3] = {&predicted_xx_gx_, &predicted_yy_gx_, &predicted_xy_gx_};
  std::vector<double>* gy[3] = {&predicted_xx_gy_, &predicted_yy_gy_, &predicted_xy_gy_};
  for (int k = 0; k < 3; ++k) extend_to_ghosts_in_place(mesh, parity[k], *components[k]);
  coupling.gradients_of(mesh, {{components[0], gx[0], gy[0]},
                               {components[1], gx[1], gy[1]},
                               {components[2], gx[2], gy[2]}});

  const double* value[3] = {components[0]->data(), components[1]->data(), components[2]->data()};
  const double* slope_x[3] = {gx[0]->data(), gx[1]->data(), gx[2]->data()};
  const double* slope_y[3] = {gy[0]->data(), gy[1]->data(), gy[2]->data()};
  const auto n_faces = static_cast<long>(mesh.n_faces());
  face_traction_x_.resize(n_faces);
  face_traction_y_.resize(n_faces);
  face_power_.resize(n_faces);
#pragma omp parallel for schedule(guided)
  for (long f = 0; f < n_faces; ++f) {
    const FaceKind kind = coupling.face_kind[f];
    const bool void_only = particles.is_void[mesh.face_left[f]] &&
                           (mesh.is_boundary_face(f) || particles.is_void[mesh.particle_of(mesh.face_right[f])]);
    if (kind == FaceKind::free_surface || face_parted[f] || void_only) {
      // Void/material face (criterion ii) or a face the hydro step let part (HydroOperator::
      // face_parted: tension beyond the limit, or a slip interface in tension): no traction,
      // no work; and none between void cells or at the void's walls (no stress, no gradient).
      face_traction_x_[f] = face_traction_y_[f] = face_power_[f] = 0.0;
      continue;
    }
    const double nx = mesh.face_normal_x[f], ny = mesh.face_normal_y[f];
    const double mx = mesh.face_mid_x[f], my = mesh.face_mid_y[f];
    // Edge-interpolated stress of the cell at point c, eqs (37)-(38).
    // (Point c may be a cell's image across a periodic seam: its values, its particle's gradients.)
    auto edge_stress = [&](int c, double out[3]) {
      const int s = mesh.particle_of(c);
      const double dx = mx - points.x[c], dy = my - points.y[c];
      for (int k = 0; k < 3; ++k) out[k] = value[k][c] + slope_x[k][s] * dx + slope_y[k][s] * dy;
    };
    const int l = mesh.face_left[f], r = mesh.face_right[f];
    double left[3], right[3];
    edge_stress(l, left);
    double u_tangential;
    const double tx = -ny, ty = nx;  // t: n turned 90 degrees counter-clockwise
    // The other side, by the kind of face.
    switch (kind) {
      case FaceKind::outflow:  // transmissive: the cell's own stress beyond (as in the hydro step)
        for (int k = 0; k < 3; ++k) right[k] = left[k];
        u_tangential = particles.u[l] * tx + particles.v[l] * ty;
        break;
      case FaceKind::wall:  // the mirror image; the tangential velocity is unchanged by it
        mirrored_stress(nx, ny, left, right);
        u_tangential = particles.u[l] * tx + particles.v[l] * ty;
        break;
      default: {  // two cells (welded, across a seam, or a slip interface)
        edge_stress(r, right);
        // Linear interpolation of the particle velocities to where the segment between them
        // crosses the face (its midpoint, on a Voronoi mesh).
        const int rp = mesh.particle_of(r);
        u_tangential = 0.5 * ((particles.u[l] + particles.u[rp]) * tx + (particles.v[l] + particles.v[rp]) * ty);
      }
    }
    const double s_xx = 0.5 * (left[0] + right[0]);  // eq. (36)
    const double s_yy = 0.5 * (left[1] + right[1]);
    const double s_xy = 0.5 * (left[2] + right[2]);
    // Traction on the left cell's face, tau = s_avg n, and its power at w = u* n + u_tt t.
    double tau_x = s_xx * nx + s_xy * ny, tau_y = s_xy * nx + s_yy * ny;
    const double u_normal = face_velocity[f];
    if (kind == FaceKind::slip_interface) slip_traction(nx, ny, tau_x, tau_y);
    face_traction_x_[f] = tau_x;
    face_traction_y_[f] = tau_y;
    face_power_[f] = tau_x * (u_normal * nx + u_tangential * tx) + tau_y * (u_normal * ny + u_tangential * ty);
  }

  // Conservative update, eq. (40): m u^{n+1} = m u~ + dt sum S tau, m E^{n+1} = m E~ + dt sum S tau.w
  const auto n = static_cast<long>(mesh.n_cells);
  const std::span<const double> area = coordinates.face_area(mesh);
  const bool sources = coordinates.has_momentum_sources();
#pragma omp parallel for schedule(guided)
  for (long c = 0; c < n; ++c) {
    double force_x = 0.0, force_y = 0.0, power = 0.0;
    for (int k = mesh.cell_face_offset[c]; k < mesh.cell_face_offset[c + 1]; ++k) {
      const int f = mesh.cell_faces[k];
      const double weight = mesh.outward_sign(f, static_cast<int>(c)) * area[f];
      force_x += weight * face_traction_x_[f];
      force_y += weight * face_traction_y_[f];
      power += weight * face_power_[f];
    }
    if (sources)
      coordinates.stress_source(mesh, static_cast<int>(c), predicted_xx_[c], predicted_yy_[c],
                                predicted_xy_[c], force_x, force_y);
    if (force_x == 0.0 && force_y == 0.0 && power == 0.0) continue;
    const double m = particles.mass[c];
    const double u = particles.u[c], v = particles.v[c];
    const double total_energy = particles.internal_energy[c] + 0.5 * (u * u + v * v) + dt * power / m;
    const double u_new = u + dt * force_x / m, v_new = v + dt * force_y / m;
    particles.u[c] = u_new;
    particles.v[c] = v_new;
    particles.internal_energy[c] = total_energy - 0.5 * (u_new * u_new + v_new * v_new);
  }
}

// Stage 3, eqs (42)-(44): time-centred rates, rotation from s^n, radial return.
void DeviatoricOperator::final_stress(double dt, const Coordinates& coordinates,
                                      const MaterialTable& materials, Particles& particles) {
  const auto n = static_cast<long>(particles.size());
  plastic_work_per_particle_.resize(n);
  const VelocityGradient& a = hydro_gradient_;
  const VelocityGradient& b = final_gradient_;
#pragma omp parallel for schedule(guided)
  for (long i = 0; i < n; ++i) {
    plastic_work_per_particle_[i] = 0.0;
    if (!has_strength(materials, particles, i)) continue;
    const Material& material = materials[particles.material[i]];
    const double mu = shear_modulus_[i];
    double s_xx = particles.deviatoric_xx[i], s_yy = particles.deviatoric_yy[i];
    double s_xy = particles.deviatoric_xy[i];
    const double u_x = 0.5 * (a.u_x[i] + b.u_x[i]), u_y = 0.5 * (a.u_y[i] + b.u_y[i]);
    const double v_x = 0.5 * (a.v_x[i] + b.v_x[i]), v_y = 0.5 * (a.v_y[i] + b.v_y[i]);
    const double volumetric = coordinates.volumetric_strain_rate(static_cast<int>(i), u_x, v_y);
    const StressIncrement d =
        elastic_increment(dt, mu, u_x, u_y, v_x, v_y, volumetric, s_xx, s_yy, s_xy);  // eq. (43)
    s_xx += d.xx;
    s_yy += d.yy;
    s_xy += d.xy;
    // The flow stress of the step's state (Johnson-Cook hardens with eps_p, the strain rate and
    // softens with temperature); the plastic work below uses the same Y.
    const double yield = material.strength->yield_stress(strength_state(
        material, particles, i, equivalent_strain_rate(u_x, u_y, v_x, v_y, volumetric)));
    const double plastic_increment =
        radial_return(material.yield_criterion, yield, mu, s_xx, s_yy, s_xy);  // eq. (44)
    particles.deviatoric_xx[i] = s_xx;
    particles.deviatoric_yy[i] = s_yy;
    particles.deviatoric_xy[i] = s_xy;
    particles.plastic_strain[i] += plastic_increment;
    // Perfectly plastic flow at the equivalent stress Y does work Y d(eps_p) per unit volume.
    plastic_work_per_particle_[i] = yield * plastic_increment * particles.mass[i] / particles.density[i];
  }
  plastic_work_ = 0.0;  // summed in particle order: independent of the thread count
  for (long i = 0; i < n; ++i) plastic_work_ += plastic_work_per_particle_[i];
}

}  // namespace tessera
