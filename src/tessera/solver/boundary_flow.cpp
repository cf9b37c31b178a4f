#include "tessera/solver/boundary_flow.hpp"

#include <algorithm>
#include <array>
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

namespace {

constexpr long kFacesPerBlock = 4096;

// Adds, side by side, what each boundary face of a material cell gives, terms(f, momentum_x,
// momentum_y, energy) adding to the three: the faces in blocks of kFacesPerBlock, the blocks in
// threads, each block's sums added in block order (the same bits whatever the thread count).
template <class FaceTerms>
void add_by_side(const Mesh& mesh, const Particles& particles, FaceTerms terms, BoundaryFlow& flow) {
  const auto n_faces = static_cast<long>(mesh.n_faces());
  const long n_blocks = (n_faces + kFacesPerBlock - 1) / kFacesPerBlock;
#pragma omp parallel for schedule(static, 1) ordered
  for (long b = 0; b < n_blocks; ++b) {
    std::array<double, 4> momentum_x{}, momentum_y{}, energy{};
    for (long f = b * kFacesPerBlock; f < std::min(n_faces, (b + 1) * kFacesPerBlock); ++f) {
      if (!mesh.is_boundary_face(f) || particles.is_void[mesh.face_left[f]]) continue;
      const int s = static_cast<int>(mesh.ghost_face_side(f));
      terms(f, momentum_x[s], momentum_y[s], energy[s]);
    }
#pragma omp ordered
    for (int s = 0; s < 4; ++s) {
      flow.momentum_x[s] += momentum_x[s];
      flow.momentum_y[s] += momentum_y[s];
      flow.energy[s] += energy[s];
    }
  }
}

}  // namespace

void BoundaryFlow::add_pressure_fluxes(double dt, const Mesh& mesh, const Coordinates& coordinates,
                                       const Particles& particles,
                                       const std::vector<double>& face_pressure,
                                       const std::vector<double>& face_velocity) {
  const std::span<const double> area = coordinates.face_area(mesh);
  add_by_side(mesh, particles,
              [&](long f, double& momentum_x, double& momentum_y, double& energy) {
                const double impulse = dt * face_pressure[f] * area[f];  // along the left cell's outward n
                momentum_x += impulse * mesh.face_normal_x[f];
                momentum_y += impulse * mesh.face_normal_y[f];
                energy += impulse * face_velocity[f];
              },
              *this);
}

void BoundaryFlow::add_traction_fluxes(double dt, const Mesh& mesh, const Coordinates& coordinates,
                                       const Particles& particles,
                                       const std::vector<double>& traction_x,
                                       const std::vector<double>& traction_y,
                                       const std::vector<double>& power) {
  const std::span<const double> area = coordinates.face_area(mesh);
  add_by_side(mesh, particles,
              [&](long f, double& momentum_x, double& momentum_y, double& energy) {
                const double weight = dt * area[f];
                momentum_x -= weight * traction_x[f];
                momentum_y -= weight * traction_y[f];
                energy -= weight * power[f];
              },
              *this);
}

}  // namespace tessera
