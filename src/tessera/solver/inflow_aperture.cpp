#include "tessera/solver/inflow_aperture.hpp"

#include <algorithm>
#include <cmath>

namespace tessera {

namespace {

// A wall seen from inside the box: where it lies, which way is in, and which coordinate runs
// along it.
struct WallFrame {
  double position;          // x or y of the wall
  double inward_x, inward_y;  // unit inward normal
  bool along_is_y;          // the segment is measured along y (an x wall)
};

WallFrame frame_of(Side wall, const Domain& d) {
  switch (wall) {
    case Side::x_min: return {d.x_min, 1.0, 0.0, true};
    case Side::x_max: return {d.x_max, -1.0, 0.0, true};
    case Side::y_min: return {d.y_min, 0.0, 1.0, false};
    case Side::y_max: return {d.y_max, 0.0, -1.0, false};
  }
  return {};
}

double box_depth(Side wall, const Domain& d) {
  return wall == Side::x_min || wall == Side::x_max ? d.width() : d.height();
}

// Distance in from the wall of the nearest particle on the segment; the box depth if none.
double front_depth(const InflowSpec& spec, const WallFrame& wall, const Domain& domain,
                   const Particles& particles) {
  double front = box_depth(spec.wall, domain);
  for (std::size_t i = 0; i < particles.size(); ++i) {
    const double along = wall.along_is_y ? particles.y[i] : particles.x[i];
    if (along < spec.from || along > spec.to) continue;
    const double depth = wall.inward_x * (particles.x[i] - wall.position) +
                         wall.inward_y * (particles.y[i] - wall.position);
    front = std::min(front, depth);
  }
  return front;
}

std::size_t layer_count(const InflowSpec& spec) {
  return static_cast<std::size_t>(std::max(1L, std::lround((spec.to - spec.from) / spec.spacing)));
}

}  // namespace

InflowAperture::InflowAperture(std::vector<InflowSpec> specs, const Domain& domain)
    : specs_(std::move(specs)), domain_(domain) {}

std::size_t InflowAperture::add_layers(Particles& particles, const MaterialTable& materials,
                                       BoundaryFlow* flow) const {
  const std::size_t before = particles.size();
  for (const InflowSpec& spec : specs_) {
    const std::size_t first = particles.size();
    const WallFrame wall = frame_of(spec.wall, domain_);
    const std::size_t n = layer_count(spec);
    const double pitch = (spec.to - spec.from) / static_cast<double>(n);
    const double mass = spec.density * spec.spacing * pitch;
    const double u = spec.speed * wall.inward_x, v = spec.speed * wall.inward_y;
    // One spacing behind the front, while that is at least half a spacing in from the wall.
    for (double depth = front_depth(spec, wall, domain_, particles) - spec.spacing;
         depth >= 0.5 * spec.spacing; depth -= spec.spacing) {
      for (std::size_t k = 0; k < n; ++k) {
        const double along = spec.from + (static_cast<double>(k) + 0.5) * pitch;
        const double normal = wall.position + depth * (wall.inward_x + wall.inward_y);  // +-1
        const double x = wall.along_is_y ? normal : along;
        const double y = wall.along_is_y ? along : normal;
        particles.add(x, y, u, v, mass, spec.density, spec.internal_energy, spec.material,
                      spec.is_void);
      }
    }
    if (flow)
      for (std::size_t i = first; i < particles.size(); ++i) flow->add_particle(particles, i, spec.wall, -1.0);
  }
  for (std::size_t i = before; i < particles.size(); ++i) {
    const EquationOfState& eos = *materials[particles.material[i]].eos;
    particles.pressure[i] = eos.pressure(particles.density[i], particles.internal_energy[i]);
    particles.sound_speed[i] =
        std::sqrt(eos.sound_speed_squared(particles.density[i], particles.internal_energy[i]));
  }
  return particles.size() - before;
}

double wall_face_velocity(const std::vector<InflowSpec>& specs, const Mesh& mesh, std::size_t f) {
  if (specs.empty()) return 0.0;
  const std::size_t g = static_cast<std::size_t>(mesh.face_right[f]) - mesh.n_cells;
  if (mesh.is_corner_image(g)) return 0.0;  // never on a segment
  const Side wall = mesh.ghost_face_side(f);
  const bool x_wall = wall == Side::x_min || wall == Side::x_max;
  const double along = x_wall ? mesh.face_mid_y[f] : mesh.face_mid_x[f];
  for (const InflowSpec& spec : specs)
    if (spec.wall == wall && along >= spec.from && along <= spec.to) return -spec.speed;
  return 0.0;
}

}  // namespace tessera
