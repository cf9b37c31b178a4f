#pragma once
// Particle state: the only permanent objects of a free-Lagrange run (paper section 3.1).
// Structure of arrays of double, one entry per particle, SI units.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace tessera {

struct Particles {
  // Kinematics.
  std::vector<double> x, y;  // position [m]
  std::vector<double> u, v;  // velocity [m/s]
  // Thermodynamics. The thermodynamic volume is mass / density (eq. 29).
  std::vector<double> mass;             // [kg per metre of depth]
  std::vector<double> density;          // [kg/m^3]
  std::vector<double> internal_energy;  // specific [J/kg]
  std::vector<double> pressure;         // [Pa], from the EOS
  std::vector<double> sound_speed;      // [m/s], from the EOS
  // Strength (section 2.2): deviatoric stress and accumulated equivalent plastic strain.
  std::vector<double> deviatoric_xx, deviatoric_yy, deviatoric_xy;  // [Pa]
  std::vector<double> plastic_strain;                                // [-]
  // Mesh: the weight of the particle's power cell [m^2] (mesh/delaunay_triangulation.hpp), set
  // so that the cell's area follows m / rho (solver/volume_matching.hpp); 0: a Voronoi cell.
  std::vector<double> power_weight;
  // Identity.
  std::vector<long> id;               // never changes, never reused (outputs, probes)
  std::vector<int> material;         // index into the material table
  std::vector<std::uint8_t> is_void;  // 1 for void particles (section 3.5)
  std::vector<std::uint8_t> failed;   // 1 once the particle has spalled (material/tensile_failure.hpp)
  long next_id = 0;                   // the id the next new particle gets

  std::size_t size() const { return x.size(); }
  // New entries are zero but for their ids, next_id onwards; shrinking keeps the first n.
  void resize(std::size_t n);

  // Appends one particle with zero deviatoric stress and plastic strain; pressure and sound
  // speed are left at 0 until the EOS is evaluated.
  void add(double px, double py, double pu, double pv, double pmass, double pdensity,
           double pinternal_energy, int pmaterial, bool pvoid);

  // Copies particle `from` over particle `to` (every field), for closing up the arrays.
  void move_particle(std::size_t from, std::size_t to);

  // Drops every particle i < leaves.size() with leaves[i] != 0 and closes up the arrays in
  // order (particles past the flags, e.g. appended since, stay); returns how many left.
  std::size_t remove_flagged(const std::vector<std::uint8_t>& leaves);

  double volume(std::size_t i) const { return mass[i] / density[i]; }
};

// Every per-particle array of doubles, with the name outputs give it (snapshots, checkpoints).
struct ParticleArray {
  const char* name;
  std::vector<double> Particles::*member;
};

inline constexpr ParticleArray kParticleArrays[] = {
    {"x", &Particles::x},
    {"y", &Particles::y},
    {"u", &Particles::u},
    {"v", &Particles::v},
    {"mass", &Particles::mass},
    {"density", &Particles::density},
    {"internal_energy", &Particles::internal_energy},
    {"pressure", &Particles::pressure},
    {"sound_speed", &Particles::sound_speed},
    {"deviatoric_xx", &Particles::deviatoric_xx},
    {"deviatoric_yy", &Particles::deviatoric_yy},
    {"deviatoric_xy", &Particles::deviatoric_xy},
    {"plastic_strain", &Particles::plastic_strain},
    {"power_weight", &Particles::power_weight}};

// Calls visit(name, array) for every per-particle array, the doubles of kParticleArrays then
// id, material, is_void and failed. Resizing, copying and every file go through it, so a new array is one
// more entry here. `SomeParticles` is Particles or const Particles.
template <class SomeParticles, class Visit>
void for_each_particle_array(SomeParticles& particles, Visit visit) {
  for (const ParticleArray& array : kParticleArrays) visit(array.name, particles.*array.member);
  visit("id", particles.id);
  visit("material", particles.material);
  visit("is_void", particles.is_void);
  visit("failed", particles.failed);
}

}  // namespace tessera
