#include "tessera/diagnostics/volume_error.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace tessera {

double volume_error(const Mesh& mesh, const Coordinates& coordinates, const Particles& particles,
                    int cell) {
  const double thermodynamic = particles.volume(cell);
  return (coordinates.cell_volume(mesh)[static_cast<std::size_t>(cell)] - thermodynamic) / thermodynamic;
}

std::vector<double> volume_errors(const Mesh& mesh, const Coordinates& coordinates,
                                  const Particles& particles) {
  assert(mesh.n_cells == particles.size());
  std::vector<double> errors(particles.size());
  for (std::size_t i = 0; i < particles.size(); ++i)
    errors[i] = volume_error(mesh, coordinates, particles, static_cast<int>(i));
  return errors;
}

double largest_surface_volume_error(const Mesh& mesh, const Coordinates& coordinates,
                                    const Particles& particles) {
  double largest = 0.0;
  for (std::size_t f = 0; f < mesh.n_faces(); ++f) {
    if (mesh.is_boundary_face(f)) continue;
    const int l = mesh.face_left[f], r = mesh.particle_of(mesh.face_right[f]);
    if (particles.is_void[l] == particles.is_void[r]) continue;
    largest = std::max(largest, std::abs(volume_error(mesh, coordinates, particles,
                                                      particles.is_void[l] ? r : l)));
  }
  return largest;
}

}  // namespace tessera
