#include "tessera/solver/particle_merging.hpp"

#include <cmath>
#include <limits>

namespace tessera {

namespace {

bool may_merge(const Particles& particles, int c) {
  return !particles.is_void[c] && !particles.failed[c];
}

// Particle b merged into particle a (see the header): every conserved sum kept.
void merge_into(int a, int b, const MaterialTable& materials, Particles& particles) {
  const double m_a = particles.mass[a], m_b = particles.mass[b], m = m_a + m_b;
  const double v_a = particles.volume(a), v_b = particles.volume(b), volume = v_a + v_b;
  const double u = (m_a * particles.u[a] + m_b * particles.u[b]) / m;
  const double v = (m_a * particles.v[a] + m_b * particles.v[b]) / m;
  const auto kinetic = [&](int i) {
    return 0.5 * particles.mass[i] * (particles.u[i] * particles.u[i] + particles.v[i] * particles.v[i]);
  };
  const double energy = m_a * particles.internal_energy[a] + m_b * particles.internal_energy[b] +
                        kinetic(a) + kinetic(b) - 0.5 * m * (u * u + v * v);
  const auto mass_mean = [&](std::vector<double>& field) {
    field[a] = (m_a * field[a] + m_b * field[b]) / m;
  };
  const auto volume_mean = [&](std::vector<double>& field) {
    field[a] = (v_a * field[a] + v_b * field[b]) / volume;
  };
  mass_mean(particles.x);
  mass_mean(particles.y);
  mass_mean(particles.plastic_strain);
  volume_mean(particles.deviatoric_xx);
  volume_mean(particles.deviatoric_yy);
  volume_mean(particles.deviatoric_xy);
  volume_mean(particles.power_weight);
  particles.u[a] = u;
  particles.v[a] = v;
  particles.mass[a] = m;
  particles.density[a] = m / volume;
  particles.internal_energy[a] = energy / m;
  const EquationOfState& eos = *materials[particles.material[a]].eos;
  particles.pressure[a] = eos.pressure(particles.density[a], particles.internal_energy[a]);
  particles.sound_speed[a] =
      std::sqrt(eos.sound_speed_squared(particles.density[a], particles.internal_energy[a]));
}

}  // namespace

long ParticleMerging::merge_crowded(const Mesh& mesh, const PointPositions& points,
                                    const Coordinates& coordinates,
                                    const MaterialTable& materials, double closer_than,
                                    Particles& particles) {
  if (!(closer_than > 0.0)) return 0;
  const auto n = static_cast<long>(mesh.n_cells);
  partner_.assign(n, -1);
  // Each cell's nearest crowded neighbour, in threads (each cell writes only its own entry).
#pragma omp parallel for schedule(guided)
  for (long c = 0; c < n; ++c) {
    const int ci = static_cast<int>(c);
    if (!may_merge(particles, ci)) continue;
    const double size_c = std::sqrt(coordinates.in_plane_area(mesh, ci, particles.volume(c)));
    double nearest = std::numeric_limits<double>::infinity();
    for (int k = mesh.cell_face_offset[c]; k < mesh.cell_face_offset[c + 1]; ++k) {
      const int f = mesh.cell_faces[k];
      if (mesh.is_ghost_face(f)) continue;  // a side of the box, or across a periodic seam
      const int b = mesh.neighbour(f, ci);
      if (!may_merge(particles, b) || particles.material[b] != particles.material[c]) continue;
      const double size_b = std::sqrt(coordinates.in_plane_area(mesh, b, particles.volume(b)));
      const double distance = std::hypot(points.x[b] - points.x[c], points.y[b] - points.y[c]);
      if (distance < closer_than * std::min(size_b, size_c) && distance < nearest) {
        nearest = distance;
        partner_[c] = b;
      }
    }
  }
  // The merges in index order, so that which pairs merge does not depend on the threads.
  touched_.assign(n, 0);
  leaves_.assign(particles.size(), 0);
  long merged = 0;
  for (long c = 0; c < n; ++c) {
    const int b = partner_[c];
    if (b < 0 || touched_[c] || touched_[b]) continue;
    const int survivor = std::min(static_cast<int>(c), b), other = std::max(static_cast<int>(c), b);
    merge_into(survivor, other, materials, particles);
    touched_[c] = touched_[b] = 1;
    leaves_[other] = 1;
    ++merged;
  }
  if (merged > 0) particles.remove_flagged(leaves_);
  return merged;
}

}  // namespace tessera
