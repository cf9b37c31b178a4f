#include "tessera/solver/timestep.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tessera {

namespace {

// h_c / (c_c + |du|_c), the CFL step of cell c at Courant number 1.
double cell_crossing_time(const Mesh& mesh, const Coordinates& coordinates,
                          const Particles& particles, const std::vector<double>& signal_speed,
                          long c, bool void_has_step) {
  const CellStepTerms terms = cell_step_terms(mesh, coordinates, particles, signal_speed,
                                              static_cast<std::size_t>(c), void_has_step);
  return terms.size / (terms.signal_speed + terms.approach_speed);
}

}  // namespace

CellStepTerms cell_step_terms(const Mesh& mesh, const Coordinates& coordinates,
                              const Particles& particles, const std::vector<double>& signal_speed,
                              std::size_t c, bool void_has_step) {
  // A kinematic void cell has no waves; it only must not be crossed in one step by the
  // relative motion of its neighbours (its signal speed counts as zero).
  const bool kinematic_void = !void_has_step && particles.is_void[c];
  double perimeter = 0.0;
  double velocity_jump = 0.0;
  for (int k = mesh.cell_face_offset[c]; k < mesh.cell_face_offset[c + 1]; ++k) {
    const int f = mesh.cell_faces[k];
    const int nb = mesh.neighbour_particle(f, static_cast<int>(c));
    const bool boundary = mesh.is_boundary_face(f);
    perimeter += mesh.face_length[f];
    if (!void_has_step && !kinematic_void && !boundary && particles.is_void[nb]) continue;
    const double nx = mesh.face_normal_x[f], ny = mesh.face_normal_y[f];
    const double own = particles.u[c] * nx + particles.v[c] * ny;
    // A wall's image moves at -own along n, an outflow's at own.
    const double other = boundary ? (mesh.is_wall_face(f) ? -own : own)
                                  : particles.u[nb] * nx + particles.v[nb] * ny;
    velocity_jump = std::max(velocity_jump, std::abs(other - own));
  }
  // A material cell's own volume m / rho bounds its size too: where the mesh gives it more
  // room than it has (V_ERR > 0, eq. 46) its faces must not sweep its volume away in a step.
  const double area = kinematic_void ? mesh.cell_area[c]
                                     : std::min(mesh.cell_area[c],
                                                coordinates.in_plane_area(mesh, static_cast<int>(c),
                                                                          particles.volume(c)));
  return {2.0 * area / perimeter, kinematic_void ? 0.0 : signal_speed[c], velocity_jump};
}

StableStep cfl_timestep(const Mesh& mesh, const Coordinates& coordinates,
                        const Particles& particles, const std::vector<double>& signal_speed,
                        double cfl, bool void_has_step) {
  const auto n = static_cast<long>(mesh.n_cells);
  // The smallest crossing time over material cells and over void cells, each with its cell
  // (the lowest index among equals, whatever the thread count; a NaN wins: the worst of all).
  struct Smallest {
    double time = std::numeric_limits<double>::infinity();
    long cell = -1;
    void take(double t, long c) {
      const bool better = std::isnan(t) ? !std::isnan(time) || c < cell
                                        : !std::isnan(time) && (t < time || (t == time && c < cell));
      if (cell < 0 || better) {
        time = t;
        cell = c;
      }
    }
  };
  // The smallest crossing time over the cells that are (or are not) kinematic void.
  const auto smallest = [&](bool kinematic_void) {
    Smallest all;
#pragma omp parallel
    {
      Smallest mine;
#pragma omp for schedule(guided) nowait
      for (long c = 0; c < n; ++c) {
        if ((!void_has_step && particles.is_void[c]) != kinematic_void) continue;
        mine.take(cell_crossing_time(mesh, coordinates, particles, signal_speed, c, void_has_step), c);
      }
#pragma omp critical(tessera_cfl_timestep)
      if (mine.cell >= 0) all.take(mine.time, mine.cell);
    }
    return all;
  };
  // The kinematic void sets the step only when there is no material to set it: its cells are
  // looked at only then.
  const Smallest material = smallest(false);
  const bool material_sets_it = material.cell >= 0 && !std::isinf(material.time);
  Smallest limit = material;
  if (!material_sets_it) {
    const Smallest void_cells = smallest(true);
    if (void_cells.cell >= 0) limit = void_cells;
  }
  return StableStep{cfl * limit.time, static_cast<std::size_t>(std::max(limit.cell, 0L))};
}

}  // namespace tessera
