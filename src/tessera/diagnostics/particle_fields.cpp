#include "tessera/diagnostics/particle_fields.hpp"

#include <array>

#include "tessera/strength/yield_criterion.hpp"

namespace tessera {

namespace {

using P = const Particles&;

// The total stress is sigma = -p I + s (eq. 3).
constexpr std::array<ParticleField, 17> fields = {{
    {"u", "m/s", [](P p, std::size_t i) { return p.u[i]; }},
    {"v", "m/s", [](P p, std::size_t i) { return p.v[i]; }},
    {"density", "kg/m^3", [](P p, std::size_t i) { return p.density[i]; }},
    {"pressure", "Pa", [](P p, std::size_t i) { return p.pressure[i]; }},
    {"internal_energy", "J/kg", [](P p, std::size_t i) { return p.internal_energy[i]; }},
    {"sound_speed", "m/s", [](P p, std::size_t i) { return p.sound_speed[i]; }},
    {"deviatoric_xx", "Pa", [](P p, std::size_t i) { return p.deviatoric_xx[i]; }},
    {"deviatoric_yy", "Pa", [](P p, std::size_t i) { return p.deviatoric_yy[i]; }},
    {"deviatoric_xy", "Pa", [](P p, std::size_t i) { return p.deviatoric_xy[i]; }},
    {"stress_xx", "Pa", [](P p, std::size_t i) { return -p.pressure[i] + p.deviatoric_xx[i]; }},
    {"stress_yy", "Pa", [](P p, std::size_t i) { return -p.pressure[i] + p.deviatoric_yy[i]; }},
    {"stress_xy", "Pa", [](P p, std::size_t i) { return p.deviatoric_xy[i]; }},
    {"von_mises", "Pa",
     [](P p, std::size_t i) {
       return von_mises_stress(p.deviatoric_xx[i], p.deviatoric_yy[i], p.deviatoric_xy[i]);
     }},
    {"plastic_strain", "-", [](P p, std::size_t i) { return p.plastic_strain[i]; }},
    {"mass", "kg/m", [](P p, std::size_t i) { return p.mass[i]; }},
    {"material", "index", [](P p, std::size_t i) { return static_cast<double>(p.material[i]); }},
    {"failed", "-", [](P p, std::size_t i) { return static_cast<double>(p.failed[i]); }},
}};

}  // namespace

std::span<const ParticleField> particle_fields() { return fields; }

std::optional<ParticleField> find_particle_field(std::string_view name) {
  for (const ParticleField& field : fields)
    if (field.name == name) return field;
  return std::nullopt;
}

std::string particle_field_names() {
  std::string names;
  for (const ParticleField& field : fields)
    names += (names.empty() ? "" : ", ") + std::string(field.name);
  return names;
}

}  // namespace tessera
