#include "tessera/solver/void_population.hpp"

#include <cmath>

namespace tessera {

namespace {

// The reference area of void cell c (see the header).
double reference_area(const Mesh& mesh, const Particles& particles, int c) {
  double material_area = 0.0;
  int material_neighbours = 0;
  for (int k = mesh.cell_face_offset[c]; k < mesh.cell_face_offset[c + 1]; ++k) {
    const int f = mesh.cell_faces[k];
    if (mesh.is_wall_face(f)) continue;
    const int nb = mesh.neighbour(f, c);
    if (particles.is_void[nb]) continue;
    material_area += mesh.cell_area[nb];
    ++material_neighbours;
  }
  return material_neighbours > 0 ? material_area / material_neighbours : particles.volume(c);
}

// Whether void cell c is crushed: below fraction of its reference area, or its particle
// pressed against a wall (closer to it than fraction of its cell's size).
bool crushed(const Mesh& mesh, const PointPositions& points, double fraction, double reference,
             int c) {
  if (mesh.cell_area[c] < fraction * reference) return true;
  const double size = std::sqrt(mesh.cell_area[c]);
  for (int k = mesh.cell_face_offset[c]; k < mesh.cell_face_offset[c + 1]; ++k) {
    const int f = mesh.cell_faces[k];
    if (!mesh.is_wall_face(f)) continue;
    const int g = mesh.face_right[f];
    const double distance = 0.5 * std::hypot(points.x[g] - points.x[c], points.y[g] - points.y[c]);
    if (distance < fraction * size) return true;
  }
  return false;
}

// Whether void cell c is a bubble that the material has closed: every neighbour is material,
// and their own volumes m / rho would fill their cells and the bubble (A_c + sum A_nb <=
// sum m_nb / rho_nb). Removing it then lowers their volumetric error (eq. 46).
bool closed_bubble(const Mesh& mesh, const Particles& particles, int c) {
  double geometric = mesh.cell_area[c], thermodynamic = 0.0;
  for (int k = mesh.cell_face_offset[c]; k < mesh.cell_face_offset[c + 1]; ++k) {
    const int f = mesh.cell_faces[k];
    if (mesh.is_wall_face(f)) return false;
    const int nb = mesh.neighbour(f, c);
    if (particles.is_void[nb]) return false;
    geometric += mesh.cell_area[nb];
    thermodynamic += particles.volume(nb);
  }
  return geometric <= thermodynamic;
}

// The vertex of cell c farthest from its particle.
int farthest_vertex(const Mesh& mesh, const Particles& particles, int c) {
  int farthest = -1;
  double largest = -1.0;
  for (int k = mesh.cell_face_offset[c]; k < mesh.cell_face_offset[c + 1]; ++k) {
    const int v = mesh.first_vertex(mesh.cell_faces[k], c);
    const double d = std::hypot(mesh.vertex_x[v] - particles.x[c], mesh.vertex_y[v] - particles.y[c]);
    if (d > largest) {
      largest = d;
      farthest = v;
    }
  }
  return farthest;
}

}  // namespace

bool VoidPopulation::removal_due(const Mesh& mesh, const PointPositions& points,
                                 const VoidControl& control, const Particles& particles) const {
  const auto n = static_cast<long>(mesh.n_cells);
  bool due = false;
#pragma omp parallel for schedule(static) reduction(|| : due)
  for (long c = 0; c < n; ++c)
    if (particles.is_void[c] &&
        crushed(mesh, points, kForcedRemovalShare * control.remove_fraction,
                reference_area(mesh, particles, static_cast<int>(c)), static_cast<int>(c)))
      due = true;
  return due;
}

VoidPopulationChange VoidPopulation::adjust(const Mesh& mesh, const PointPositions& points,
                                            const VoidControl& control, Particles& particles) {
  const auto n = static_cast<long>(mesh.n_cells);
  remove_.assign(n, 0);
  split_toward_vertex_.assign(n, -1);
#pragma omp parallel for schedule(static)
  for (long c = 0; c < n; ++c) {
    if (!particles.is_void[c]) continue;
    const int ci = static_cast<int>(c);
    const double reference = reference_area(mesh, particles, ci);
    if (crushed(mesh, points, control.remove_fraction, reference, ci) ||
        closed_bubble(mesh, particles, ci))
      remove_[c] = 1;
    else if (mesh.cell_area[c] > control.split_ratio * reference)
      split_toward_vertex_[c] = farthest_vertex(mesh, particles, ci);
  }
  VoidPopulationChange change;
  // New particles first (they copy their parents), then the removals close up the arrays.
  for (long c = 0; c < n; ++c) {
    const int v = split_toward_vertex_[c];
    if (v < 0) continue;
    // The new particle is a copy of its parent, mass and density included: the reference
    // area of each half stays the parent's, so the halves are not split again and again.
    particles.add(0.5 * (particles.x[c] + mesh.vertex_x[v]), 0.5 * (particles.y[c] + mesh.vertex_y[v]),
                  particles.u[c], particles.v[c], particles.mass[c], particles.density[c],
                  particles.internal_energy[c], particles.material[c], true);
    particles.pressure.back() = particles.pressure[c];
    particles.sound_speed.back() = particles.sound_speed[c];
    ++change.added;
  }
  std::size_t kept = 0;
  const std::size_t total = particles.size();
  for (std::size_t i = 0; i < total; ++i) {
    if (i < static_cast<std::size_t>(n) && remove_[i]) {
      ++change.removed;
      continue;
    }
    if (kept != i) particles.move_particle(i, kept);
    ++kept;
  }
  particles.resize(kept);
  return change;
}

}  // namespace tessera
