#include "tessera/solver/void_motion.hpp"

#include <algorithm>
#include <cmath>

#include "tessera/solver/inflow_aperture.hpp"

namespace tessera {

namespace {
// The share of a surface cell's area error its void neighbours remove in one step (half of it
// already overshoots on a convected mesh: docs/method.md, "Void particles").
constexpr double kVolumeErrorRelaxation = 0.2;
// How strongly a void particle beside material keeps to its neighbours' mean velocity where
// the normals of its faces with material leave its velocity free (see below).
constexpr double kTangentialRegularisation = 0.1;
// The nearest a void particle comes to a material neighbour, as a fraction of that cell's size
// sqrt(m / rho): the face between them stays a quarter of the size from the material particle.
constexpr double kMaterialStandoff = 0.5;
}  // namespace

void KinematicVoid::update_velocities(double dt, const Mesh& mesh, const PointPositions& points,
                                      const Coordinates& coordinates,
                                      const std::vector<InflowSpec>& inflow,
                                      Particles& particles) {
  const auto n = static_cast<long>(mesh.n_cells);
  new_u_.resize(n);
  new_v_.resize(n);
  void_face_length_.resize(n);
  // Per material cell, the length of its faces with void (its free surface); the work is in
  // the material cells, which lie together in the index range (chunks on demand, as below).
#pragma omp parallel for schedule(dynamic, 1024)
  for (long c = 0; c < n; ++c) {
    double length = 0.0;
    if (!particles.is_void[c])
      for (int k = mesh.cell_face_offset[c]; k < mesh.cell_face_offset[c + 1]; ++k) {
        const int f = mesh.cell_faces[k];
        if (!mesh.is_boundary_face(f) && particles.is_void[mesh.neighbour_particle(f, static_cast<int>(c))])
          length += mesh.face_length[f];
      }
    void_face_length_[c] = length;
  }
// The work is in the void cells, which lie together in the index range (a region's particles
// are made one after another, new void comes at the end): guided scheduling's first chunk, half
// the range, would hand one thread nearly all of it; chunks on demand share it out.
#pragma omp parallel for schedule(dynamic, 1024)
  for (long c = 0; c < n; ++c) {
    new_u_[c] = particles.u[c];
    new_v_[c] = particles.v[c];
    if (!particles.is_void[c]) continue;
    const int ci = static_cast<int>(c);
    double surface_weight = 0.0, surface_u = 0.0, surface_v = 0.0;
    // The normal equations of the faces with material, sum_k S_k n_k n_k^T w = sum_k S_k n_k b_k.
    double normal_xx = 0.0, normal_xy = 0.0, normal_yy = 0.0, normal_rhs_x = 0.0, normal_rhs_y = 0.0;
    double void_weight = 0.0, void_u = 0.0, void_v = 0.0;
    for (int k = mesh.cell_face_offset[c]; k < mesh.cell_face_offset[c + 1]; ++k) {
      const int f = mesh.cell_faces[k];
      const int nb_point = mesh.neighbour(f, ci);
      const int nb = mesh.particle_of(nb_point);
      const double length = mesh.face_length[f];
      // Unit normal from this cell toward the neighbour.
      const double sign = mesh.outward_sign(f, ci);
      const double nx = sign * mesh.face_normal_x[f], ny = sign * mesh.face_normal_y[f];
      const double dx = points.x[nb_point] - points.x[c], dy = points.y[nb_point] - points.y[c];
      const double weight = length / std::sqrt(dx * dx + dy * dy);
      if (mesh.is_boundary_face(f)) {
        // The mirror image across a wall moving at w along n has normal velocity 2 w - u_n;
        // an outflow's image moves with the cell.
        const double w = wall_face_velocity(inflow, mesh, f);
        const double un = particles.u[c] * nx + particles.v[c] * ny;
        const double reversal = mesh.is_wall_face(f) ? 2.0 * (w - un) : 0.0;
        void_weight += weight;
        void_u += weight * (particles.u[c] + reversal * nx);
        void_v += weight * (particles.v[c] + reversal * ny);
        continue;
      }
      if (particles.is_void[nb]) {
        void_weight += weight;
        void_u += weight * particles.u[nb];
        void_v += weight * particles.v[nb];
        continue;
      }
      // A material neighbour: follow it, drawn toward it so as to remove its share S_k / S_void
      // of a fraction of the material cell's area error within this step: moving the face's
      // particle by d along n moves the face by d / 2 and changes the cell's area by S_k d / 2.
      // The pull stops kMaterialStandoff of the cell's size short of the material particle (and
      // pushes a void particle nearer than that back out): drawn onto the particle, the face
      // would pass through it, no further pull could shrink the cell, and the power weight
      // beside it would be held near 0 (solver/volume_matching.hpp) while the cell stayed large.
      const double thermodynamic_area = coordinates.in_plane_area(mesh, nb, particles.volume(nb));
      const double excess = mesh.cell_area[nb] - thermodynamic_area;
      const double room = dx * nx + dy * ny - kMaterialStandoff * std::sqrt(thermodynamic_area);
      const double pull = std::min(kVolumeErrorRelaxation * 2.0 * excess / (void_face_length_[nb] * dt),
                                   room / dt);
      surface_weight += length;
      surface_u += length * (particles.u[nb] + pull * nx);
      surface_v += length * (particles.v[nb] + pull * ny);
      const double normal_target = particles.u[nb] * nx + particles.v[nb] * ny + pull;
      normal_xx += length * nx * nx;
      normal_xy += length * nx * ny;
      normal_yy += length * ny * ny;
      normal_rhs_x += length * nx * normal_target;
      normal_rhs_y += length * ny * normal_target;
    }
    if (surface_weight > 0.0) {
      // Each face's normal velocity matched to its material's (least squares over the faces),
      // the mean velocity filling in what the normals leave free (along a flat surface, its
      // tangent): minimise sum_k S_k (w.n_k - b_k)^2 + alpha sum_k S_k |w - mean|^2.
      const double mean_u = surface_u / surface_weight, mean_v = surface_v / surface_weight;
      const double regular = kTangentialRegularisation * surface_weight;
      const double a = normal_xx + regular, b = normal_xy, d = normal_yy + regular;
      const double rx = normal_rhs_x + regular * mean_u, ry = normal_rhs_y + regular * mean_v;
      const double determinant = a * d - b * b;
      new_u_[c] = (d * rx - b * ry) / determinant;
      new_v_[c] = (a * ry - b * rx) / determinant;
    } else if (void_weight > 0.0) {
      new_u_[c] = void_u / void_weight;
      new_v_[c] = void_v / void_weight;
    }
  }
#pragma omp parallel for schedule(guided)
  for (long c = 0; c < n; ++c) {
    particles.u[c] = new_u_[c];
    particles.v[c] = new_v_[c];
  }
}

}  // namespace tessera
