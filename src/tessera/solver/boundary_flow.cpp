#include "tessera/solver/boundary_flow.hpp"

#include <span>

namespace tessera {

void BoundaryFlow::add_particle(const Particles& particles, std::size_t i, Side side, double share) {
  if (particles.is_void[i]) return;
  const int s = static_cast<int>(side);
  const double m = share * particles.mass[i], u = particles.u[i], v = particles.v[i];
  mass[s] += m;
  momentum_x[s] += m * u;
  momentum_y[s] += m * v;
  energy[s] += m * (particles.internal_energy[i] + 0.5 * (u * u + v * v));
}

// Face order, serially: the sums do not depend on the thread count.
void BoundaryFlow::add_pressure_fluxes(double dt, const Mesh& mesh, const Coordinates& coordinates,
                                       const Particles& particles,
                                       const std::vector<double>& face_pressure,
                                       const std::vector<double>& face_velocity) {
  const std::span<const double> area = coordinates.face_area(mesh);
  for (std::size_t f = 0; f < mesh.n_faces(); ++f) {
    if (!mesh.is_boundary_face(f) || particles.is_void[mesh.face_left[f]]) continue;
    const int s = static_cast<int>(mesh.ghost_face_side(f));
    const double impulse = dt * face_pressure[f] * area[f];  // along the left cell's outward n
    momentum_x[s] += impulse * mesh.face_normal_x[f];
    momentum_y[s] += impulse * mesh.face_normal_y[f];
    energy[s] += impulse * face_velocity[f];
  }
}

void BoundaryFlow::add_traction_fluxes(double dt, const Mesh& mesh, const Coordinates& coordinates,
                                       const Particles& particles,
                                       const std::vector<double>& traction_x,
                                       const std::vector<double>& traction_y,
                                       const std::vector<double>& power) {
  const std::span<const double> area = coordinates.face_area(mesh);
  for (std::size_t f = 0; f < mesh.n_faces(); ++f) {
    if (!mesh.is_boundary_face(f) || particles.is_void[mesh.face_left[f]]) continue;
    const int s = static_cast<int>(mesh.ghost_face_side(f));
    const double weight = dt * area[f];
    momentum_x[s] -= weight * traction_x[f];
    momentum_y[s] -= weight * traction_y[f];
    energy[s] -= weight * power[f];
  }
}

}  // namespace tessera
