#include "tessera/solver/void_population.hpp"

#include <algorithm>
#include <cmath>

namespace tessera {

namespace {

// The areas of cell c's neighbours across its interior faces, material and void apart.
struct NeighbourAreas {
  double material = 0.0, void_cells = 0.0;
  int n_material = 0, n_void = 0;
};
NeighbourAreas neighbour_areas(const Mesh& mesh, const Particles& particles, int c) {
  NeighbourAreas areas;
  for (int k = mesh.cell_face_offset[c]; k < mesh.cell_face_offset[c + 1]; ++k) {
    const int f = mesh.cell_faces[k];
    if (mesh.is_boundary_face(f)) continue;
    const int nb = mesh.neighbour_particle(f, c);
    if (particles.is_void[nb]) {
      areas.void_cells += mesh.cell_area[nb];
      ++areas.n_void;
    } else {
      areas.material += mesh.cell_area[nb];
      ++areas.n_material;
    }
  }
  return areas;
}

// The reference area of void cell c (see the header).
double reference_area(const Mesh& mesh, const Coordinates& coordinates, const Particles& particles,
                      int c) {
  const NeighbourAreas areas = neighbour_areas(mesh, particles, c);
  return areas.n_material > 0 ? areas.material / areas.n_material
                              : coordinates.in_plane_area(mesh, c, particles.volume(c));
}

// Whether void cell c, larger than split_ratio times its reference, is to be split. One that
// touches material is: its reference is the surface's resolution. One in the open void only if
// it is also larger than split_ratio / 2 times the mean area of its void neighbours: opened up
// among them. Its reference is its own initial area, so without that test a fine void cell
// carried into coarse void (by ejecta) split there, its copies kept its small reference and
// split again, and the fine void spread through the coarse: 28,700 particles became 90,000 by
// 3 us in the aluminium high-velocity impact with void at the projectile's 0.132 mm spacing.
bool spread_thin(const Mesh& mesh, const Particles& particles, double split_ratio,
                 double reference, int c) {
  if (!(mesh.cell_area[c] > split_ratio * reference)) return false;
  const NeighbourAreas areas = neighbour_areas(mesh, particles, c);
  return areas.n_material > 0 || areas.n_void == 0 ||
         mesh.cell_area[c] > 0.5 * split_ratio * areas.void_cells / areas.n_void;
}

// Whether void cell c is crushed: below fraction of its reference area, or its particle
// pressed against a side of the box (closer to it than fraction of its cell's size).
bool crushed(const Mesh& mesh, const PointPositions& points, double fraction, double reference,
             int c) {
  if (mesh.cell_area[c] < fraction * reference) return true;
  const double size = std::sqrt(mesh.cell_area[c]);
  for (int k = mesh.cell_face_offset[c]; k < mesh.cell_face_offset[c + 1]; ++k) {
    const int f = mesh.cell_faces[k];
    if (!mesh.is_boundary_face(f)) continue;
    const int g = mesh.face_right[f];
    const double distance = 0.5 * std::hypot(points.x[g] - points.x[c], points.y[g] - points.y[c]);
    if (distance < fraction * size) return true;
  }
  return false;
}

// Whether the material around void cell c has closed on it: the material neighbours converge
// on it (sum_k S_k (u_k - u_mean) . n_k < 0, n_k toward neighbour k, u_mean their face-weighted
// mean velocity: their own motion, not the void's), and their own volumes m / rho exceed their
// cells by at least the part of c's area that removing c would give them (their share of its
// perimeter), so that the removal lowers their volumetric error (eq. 46). A bubble the
// material fills goes, and void in a closing corner; void drawn into a gap that opens stays.
// Only cells smaller than their reference: a well-resolved void cell is kept.
bool closed_by_material(const Mesh& mesh, const Coordinates& coordinates, const Particles& particles,
                        double reference, int c) {
  if (mesh.cell_area[c] >= reference) return false;
  double perimeter = 0.0, material_perimeter = 0.0, shortfall = 0.0;
  double mean_u = 0.0, mean_v = 0.0;
  for (int k = mesh.cell_face_offset[c]; k < mesh.cell_face_offset[c + 1]; ++k) {
    const int f = mesh.cell_faces[k];
    perimeter += mesh.face_length[f];
    if (mesh.is_boundary_face(f)) continue;
    const int nb = mesh.neighbour_particle(f, c);
    if (particles.is_void[nb]) continue;
    material_perimeter += mesh.face_length[f];
    shortfall += coordinates.in_plane_area(mesh, nb, particles.volume(nb)) - mesh.cell_area[nb];
    mean_u += mesh.face_length[f] * particles.u[nb];
    mean_v += mesh.face_length[f] * particles.v[nb];
  }
  if (material_perimeter == 0.0 ||
      shortfall < mesh.cell_area[c] * material_perimeter / perimeter)
    return false;
  mean_u /= material_perimeter;
  mean_v /= material_perimeter;
  double convergence = 0.0;
  for (int k = mesh.cell_face_offset[c]; k < mesh.cell_face_offset[c + 1]; ++k) {
    const int f = mesh.cell_faces[k];
    if (mesh.is_boundary_face(f)) continue;
    const int nb = mesh.neighbour_particle(f, c);
    if (particles.is_void[nb]) continue;
    const double sign = mesh.outward_sign(f, c);
    convergence += mesh.face_length[f] * sign *
                   ((particles.u[nb] - mean_u) * mesh.face_normal_x[f] +
                    (particles.v[nb] - mean_v) * mesh.face_normal_y[f]);
  }
  return convergence < 0.0;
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

// The first void particle, whose material and state new void in a crack copies; -1 if none.
long void_template(const Particles& particles) {
  for (std::size_t i = 0; i < particles.size(); ++i)
    if (particles.is_void[i]) return static_cast<long>(i);
  return -1;
}

// The speed at which the two particles of face f separate along its normal.
double opening_speed(const Mesh& mesh, const Particles& particles, std::size_t f) {
  const int l = mesh.face_left[f], r = mesh.face_right[f];
  return (particles.u[r] - particles.u[l]) * mesh.face_normal_x[f] +
         (particles.v[r] - particles.v[l]) * mesh.face_normal_y[f];
}

}  // namespace

// A crack (docs/method.md, "Spall"): two material cells, one of them failed, separating
// across their common face faster than across any other face of either, whose cells have both
// grown beyond their volumes m / rho. A void particle at the midpoint of their face takes the
// opening; in one dimension, with the gap w between cells of width h, it leaves them the error
// (h - w) / 4 each against w / 2 before, so it goes in once w > h / 3: once their excess
// areas add up to a third of their mean volume.
long VoidPopulation::open_cracks(const Mesh& mesh, const Coordinates& coordinates,
                                 Particles& particles) {
  const long source = void_template(particles);
  if (source < 0) return 0;
  const std::size_t n = mesh.n_cells;
  // Each failed cell's fastest-opening face to another material cell (-1: none opens).
  fastest_opening_.assign(n, -1);
  for (std::size_t c = 0; c < n; ++c) {
    if (particles.is_void[c] || !particles.failed[c]) continue;
    const int ci = static_cast<int>(c);
    double fastest = 0.0;
    for (int k = mesh.cell_face_offset[c]; k < mesh.cell_face_offset[c + 1]; ++k) {
      const int f = mesh.cell_faces[k];
      if (mesh.is_ghost_face(f) || particles.is_void[mesh.neighbour_particle(f, ci)]) continue;
      const double speed = opening_speed(mesh, particles, f);
      if (speed > fastest) {
        fastest = speed;
        fastest_opening_[c] = f;
      }
    }
  }
  long added = 0;
  for (std::size_t f = 0; f < mesh.n_faces(); ++f) {
    if (mesh.is_ghost_face(f)) continue;  // walls, outflows and periodic seams
    const int l = mesh.face_left[f], r = mesh.face_right[f];
    if (particles.is_void[l] || particles.is_void[r] || !(particles.failed[l] || particles.failed[r]))
      continue;
    const int face = static_cast<int>(f);
    if ((particles.failed[l] && fastest_opening_[l] != face) ||
        (particles.failed[r] && fastest_opening_[r] != face) || opening_speed(mesh, particles, f) <= 0.0)
      continue;
    const double volume_l = coordinates.in_plane_area(mesh, l, particles.volume(l));
    const double volume_r = coordinates.in_plane_area(mesh, r, particles.volume(r));
    const double excess_l = mesh.cell_area[l] - volume_l, excess_r = mesh.cell_area[r] - volume_r;
    if (excess_l <= 0.0 || excess_r <= 0.0 || excess_l + excess_r < (volume_l + volume_r) / 6.0)
      continue;
    const double m_l = particles.mass[l], m_r = particles.mass[r];
    const double density = particles.density[source];
    particles.add(mesh.face_mid_x[f], mesh.face_mid_y[f],
                  (m_l * particles.u[l] + m_r * particles.u[r]) / (m_l + m_r),
                  (m_l * particles.v[l] + m_r * particles.v[r]) / (m_l + m_r),
                  density * (excess_l + excess_r), density, particles.internal_energy[source],
                  particles.material[source], true);
    particles.pressure.back() = particles.pressure[source];
    particles.sound_speed.back() = particles.sound_speed[source];
    ++added;
  }
  return added;
}

// A material cell at a free surface whose area A exceeds its own m / rho by more than
// fill_above m / rho: a void particle goes on the join from its particle to the void neighbour
// across its longest face with void, at the distance D where the power bisector with it (void
// weight 0), (D^2 + w) / (2 D), lies excess / S inside the present face (S its length): the new
// cell cuts the excess away. D stays at least half the cell's size sqrt(m / rho) from the
// material particle and as far from the void neighbour (else that neighbour is near enough for
// its own pull, solver/void_motion.hpp); where no bisector lies that far in, at the half size.
// One fill per cell and per void neighbour at a rebuild, decided in index order (the same
// whatever the threads). The new particle copies the void neighbour's state.
long VoidPopulation::fill_surfaces(const Mesh& mesh, const PointPositions& points,
                                   const Coordinates& coordinates, double fill_above,
                                   Particles& particles) {
  if (!(fill_above > 0.0)) return 0;
  const auto n = static_cast<long>(mesh.n_cells);
  fill_toward_.assign(n, -1);
#pragma omp parallel for schedule(dynamic, 1024)
  for (long c = 0; c < n; ++c) {
    if (particles.is_void[c]) continue;
    const int ci = static_cast<int>(c);
    const double volume = coordinates.in_plane_area(mesh, ci, particles.volume(ci));
    if (!(mesh.cell_area[c] > (1.0 + fill_above) * volume)) continue;
    double longest = 0.0;
    for (int k = mesh.cell_face_offset[c]; k < mesh.cell_face_offset[c + 1]; ++k) {
      const int f = mesh.cell_faces[k];
      if (mesh.is_ghost_face(f)) continue;
      const int nb = mesh.neighbour_particle(f, ci);
      if (particles.is_void[nb] && mesh.face_length[f] > longest) {
        longest = mesh.face_length[f];
        fill_toward_[c] = f;
      }
    }
  }
  void_taken_.assign(n, 0);
  long added = 0;
  for (long c = 0; c < n; ++c) {
    const int f = fill_toward_[c];
    if (f < 0) continue;
    const int ci = static_cast<int>(c);
    const int v = mesh.neighbour_particle(f, ci);
    if (void_taken_[v] || split_toward_vertex_[v] >= 0) continue;
    const double dx = points.x[v] - points.x[c], dy = points.y[v] - points.y[c];
    const double distance = std::sqrt(dx * dx + dy * dy);
    const double volume = coordinates.in_plane_area(mesh, ci, particles.volume(ci));
    const double weight = particles.power_weight[c];  // the void's is 0
    const double face_now = (distance * distance + weight) / (2.0 * distance);
    const double face_wanted = face_now - (mesh.cell_area[c] - volume) / mesh.face_length[f];
    // Where no bisector lies that far in (the excess is more than this face can cut away),
    // as far in as the standoff allows.
    const double standoff = 0.5 * std::sqrt(volume);
    double along = standoff;
    if (face_wanted > 0.0 && face_wanted * face_wanted > weight)
      along = std::max(standoff, face_wanted + std::sqrt(face_wanted * face_wanted - weight));
    if (!(distance - along >= standoff)) continue;
    const double t = along / distance;
    particles.add(points.x[c] + t * dx, points.y[c] + t * dy, particles.u[v], particles.v[v],
                  particles.mass[v], particles.density[v], particles.internal_energy[v],
                  particles.material[v], true);
    particles.pressure.back() = particles.pressure[v];
    particles.sound_speed.back() = particles.sound_speed[v];
    void_taken_[v] = 1;
    ++added;
  }
  return added;
}

bool VoidPopulation::removal_due(const Mesh& mesh, const PointPositions& points,
                                 const Coordinates& coordinates, const VoidControl& control,
                                 const Particles& particles) const {
  const auto n = static_cast<long>(mesh.n_cells);
  bool due = false;
  // The work is in the void cells, which lie together in the index range: chunks on demand
  // share it out (guided's first chunk, half the range, gave one thread all of it and two
  // threads no speedup; solver/void_motion.cpp does the same).
#pragma omp parallel for schedule(dynamic, 1024) reduction(|| : due)
  for (long c = 0; c < n; ++c)
    if (particles.is_void[c] &&
        crushed(mesh, points, kForcedRemovalShare * control.remove_fraction,
                reference_area(mesh, coordinates, particles, static_cast<int>(c)),
                static_cast<int>(c)))
      due = true;
  return due;
}

VoidPopulationChange VoidPopulation::adjust(const Mesh& mesh, const PointPositions& points,
                                            const Coordinates& coordinates,
                                            const VoidControl& control, Particles& particles) {
  const auto n = static_cast<long>(mesh.n_cells);
  remove_.assign(n, 0);
  split_toward_vertex_.assign(n, -1);
#pragma omp parallel for schedule(dynamic, 1024)  // the work is in the void cells (above)
  for (long c = 0; c < n; ++c) {
    if (!particles.is_void[c]) continue;
    const int ci = static_cast<int>(c);
    const double reference = reference_area(mesh, coordinates, particles, ci);
    if (crushed(mesh, points, control.remove_fraction, reference, ci) ||
        closed_by_material(mesh, coordinates, particles, reference, ci))
      remove_[c] = 1;
    else if (spread_thin(mesh, particles, control.split_ratio, reference, ci))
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
  if (control.open_cracks) change.added += open_cracks(mesh, coordinates, particles);
  change.added += fill_surfaces(mesh, points, coordinates, control.fill_above, particles);
  change.removed += particles.remove_flagged(remove_);
  return change;
}

}  // namespace tessera
