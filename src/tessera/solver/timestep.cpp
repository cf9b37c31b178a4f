#include "tessera/solver/timestep.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tessera {

namespace {

// h_c / (c_c + |du|_c), the CFL step of cell c at Courant number 1.
double cell_crossing_time(const Mesh& mesh, const Particles& particles,
                          const std::vector<double>& signal_speed, long c, bool void_has_step) {
  // A kinematic void cell has no waves; it only must not be crossed in one step by the
  // relative motion of its neighbours (its signal speed counts as zero).
  const bool kinematic_void = !void_has_step && particles.is_void[c];
  double perimeter = 0.0;
  double velocity_jump = 0.0;
  for (int k = mesh.cell_face_offset[c]; k < mesh.cell_face_offset[c + 1]; ++k) {
    const int f = mesh.cell_faces[k];
    const int nb = mesh.neighbour(f, static_cast<int>(c));
    perimeter += mesh.face_length[f];
    if (!void_has_step && !kinematic_void && !mesh.is_wall_face(f) && particles.is_void[nb])
      continue;
    const double nx = mesh.face_normal_x[f], ny = mesh.face_normal_y[f];
    const double own = particles.u[c] * nx + particles.v[c] * ny;
    // A wall neighbour is the mirror image: its normal velocity is -own.
    const double other = mesh.is_wall_face(f) ? -own : particles.u[nb] * nx + particles.v[nb] * ny;
    velocity_jump = std::max(velocity_jump, std::abs(other - own));
  }
  const double size = 2.0 * mesh.cell_area[c] / perimeter;
  return size / ((kinematic_void ? 0.0 : signal_speed[c]) + velocity_jump);
}

}  // namespace

double cfl_timestep(const Mesh& mesh, const Particles& particles,
                    const std::vector<double>& signal_speed, double cfl, bool void_has_step) {
  const auto n = static_cast<long>(mesh.n_cells);
  double dt = std::numeric_limits<double>::infinity();
  double dt_void = std::numeric_limits<double>::infinity();
#pragma omp parallel for schedule(static) reduction(min : dt, dt_void)
  for (long c = 0; c < n; ++c) {
    const double t = cell_crossing_time(mesh, particles, signal_speed, c, void_has_step);
    if (!void_has_step && particles.is_void[c])
      dt_void = std::min(dt_void, t);
    else
      dt = std::min(dt, t);
  }
  // The kinematic void sets the step only when there is no material to set it.
  return cfl * (std::isinf(dt) ? dt_void : dt);
}

std::size_t cfl_limiting_cell(const Mesh& mesh, const Particles& particles,
                              const std::vector<double>& signal_speed, bool void_has_step) {
  std::size_t limiting = 0;
  double smallest = std::numeric_limits<double>::infinity();
  const bool any_material =
      std::find(particles.is_void.begin(), particles.is_void.end(), 0) != particles.is_void.end();
  for (std::size_t c = 0; c < mesh.n_cells; ++c) {
    if (!void_has_step && any_material && particles.is_void[c]) continue;
    const double t =
        cell_crossing_time(mesh, particles, signal_speed, static_cast<long>(c), void_has_step);
    if (!(t >= smallest)) {  // also takes a NaN, the worst of all
      limiting = c;
      smallest = t;
      if (std::isnan(t)) break;
    }
  }
  return limiting;
}

}  // namespace tessera
