#pragma once
// The named per-particle quantities a user can ask for by name (probe fields, pictures): the
// stored state and what derives from it, each with its SI unit.
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "tessera/core/particles.hpp"

namespace tessera {

struct ParticleField {
  std::string_view name;  // e.g. "stress_xx"
  std::string_view unit;  // e.g. "Pa"; "-" for dimensionless
  double (*value)(const Particles& particles, std::size_t i);
};

// Every field: u, v, density, pressure, internal_energy, sound_speed, deviatoric_xx,
// deviatoric_yy, deviatoric_xy, stress_xx, stress_yy, stress_xy, von_mises, plastic_strain,
// mass, material, failed.
std::span<const ParticleField> particle_fields();

std::optional<ParticleField> find_particle_field(std::string_view name);

// "u, v, density, ..." for error messages.
std::string particle_field_names();

}  // namespace tessera
