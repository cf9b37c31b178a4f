// Crowded material particles merge (solver/particle_merging.hpp, docs/method.md "Crowded
// material particles merge"): two touching particles of one material closer than the given
// fraction of their size become one, with mass, momentum, volume, centre of mass and total
// energy kept to round-off; particles of different materials, void or failed particles, and a
// lattice at its own spacing never merge.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "tessera/eos/ideal_gas.hpp"
#include "tessera/mesh/coordinates.hpp"
#include "tessera/mesh/voronoi_builder.hpp"
#include "tessera/solver/particle_merging.hpp"

namespace tessera {
namespace {

constexpr double kGamma = 1.4;

MaterialTable two_gases() {
  Material a, b;
  a.name = "first gas";
  a.eos = std::make_shared<IdealGas>(kGamma);
  b.name = "second gas";
  b.eos = std::make_shared<IdealGas>(kGamma);
  return {a, b};
}

// A 10 x 10 square lattice of unit spacing (cells of area 1, density 1 + 0.01 i, energy
// 2 + 0.1 j, velocity varying over the lattice, deviatoric stress and plastic strain set), with
// particle (5, 4) moved to `distance` beside particle (4, 4) along x.
Particles lattice_with_pair(double distance) {
  Particles p;
  for (int j = 0; j < 10; ++j)
    for (int i = 0; i < 10; ++i) {
      const double rho = 1.0 + 0.01 * i;
      p.add(i + 0.5, j + 0.5, 0.3 * i - 0.1 * j, 0.2 * j, rho, rho, 2.0 + 0.1 * j, 0, false);
      p.deviatoric_xx.back() = 0.1 * i;
      p.deviatoric_yy.back() = -0.05 * j;
      p.deviatoric_xy.back() = 0.02 * (i + j);
      p.plastic_strain.back() = 0.01 * j;
    }
  // Particle (5, 4) at index 45 is drawn toward (4, 4) at index 44.
  p.x[45] = p.x[44] + distance;
  return p;
}

struct Sums {
  double mass = 0, px = 0, py = 0, volume = 0, energy = 0, mx = 0, my = 0;
};
Sums sums(const Particles& p) {
  Sums s;
  for (std::size_t i = 0; i < p.size(); ++i) {
    s.mass += p.mass[i];
    s.px += p.mass[i] * p.u[i];
    s.py += p.mass[i] * p.v[i];
    s.volume += p.volume(i);
    s.energy += p.mass[i] * (p.internal_energy[i] + 0.5 * (p.u[i] * p.u[i] + p.v[i] * p.v[i]));
    s.mx += p.mass[i] * p.x[i];
    s.my += p.mass[i] * p.y[i];
  }
  return s;
}

long merge(Particles& p, double closer_than, const MaterialTable& materials) {
  const Domain box{0.0, 10.0, 0.0, 10.0};
  Mesh mesh;
  PointPositions points;
  VoronoiMeshBuilder().build(p, box, mesh, points);
  ParticleMerging merging;
  return merging.merge_crowded(mesh, points, PlanarCoordinates(), materials, closer_than, p);
}

TEST(ParticleMerging, ACrowdedPairBecomesOneAndEverySumIsKept) {
  const MaterialTable materials = two_gases();
  Particles p = lattice_with_pair(0.2);  // 0.2 of the size 1: below 0.35
  const long id_44 = p.id[44], id_45 = p.id[45];
  const double u44 = p.u[44], u45 = p.u[45];
  const Sums before = sums(p);
  ASSERT_EQ(merge(p, 0.35, materials), 1);
  ASSERT_EQ(p.size(), 99u);
  const Sums after = sums(p);
  EXPECT_NEAR(after.mass, before.mass, 1e-15 * before.mass);
  EXPECT_NEAR(after.px, before.px, 1e-14 * std::abs(before.px));
  EXPECT_NEAR(after.py, before.py, 1e-14 * std::abs(before.py));
  EXPECT_NEAR(after.volume, before.volume, 1e-15 * before.volume);
  EXPECT_NEAR(after.energy, before.energy, 1e-15 * before.energy);
  EXPECT_NEAR(after.mx, before.mx, 1e-15 * before.mx);
  EXPECT_NEAR(after.my, before.my, 1e-15 * before.my);
  // The survivor is the lower index, keeps its id; the other's id is gone; the order stays.
  EXPECT_EQ(p.id[44], id_44);
  EXPECT_EQ(p.id[45], id_45 + 1);
  // Its velocity is the mass-weighted mean, and the kinetic energy of the pair's relative motion
  // went into its internal energy: m e = m1 e1 + m2 e2 + m1 m2 |du|^2 / (2 m).
  const double m1 = 1.04, m2 = 1.05, m = m1 + m2;
  EXPECT_NEAR(p.mass[44], m, 1e-15);
  EXPECT_NEAR(p.u[44], (m1 * u44 + m2 * u45) / m, 1e-15);
  const double e_expected = (m1 * 2.4 + m2 * 2.4 + 0.5 * m1 * m2 / m * (u45 - u44) * (u45 - u44)) / m;
  EXPECT_NEAR(p.internal_energy[44], e_expected, 1e-14);
  EXPECT_NEAR(p.density[44], m / (1.0 + 1.0), 1e-15);
  // Pressure from the EOS at the merged state; stress by volume, plastic strain by mass.
  EXPECT_NEAR(p.pressure[44], (kGamma - 1.0) * p.density[44] * p.internal_energy[44], 1e-14);
  EXPECT_NEAR(p.deviatoric_xx[44], 0.5 * (0.4 + 0.5), 1e-15);
  EXPECT_NEAR(p.plastic_strain[44], 0.04, 1e-15);
}

TEST(ParticleMerging, ALatticeAtItsSpacingAndAPairFartherThanTheFractionStay) {
  const MaterialTable materials = two_gases();
  Particles lattice = lattice_with_pair(1.0);  // no pair at all
  EXPECT_EQ(merge(lattice, 0.5, materials), 0);
  Particles pair = lattice_with_pair(0.4);
  EXPECT_EQ(merge(pair, 0.35, materials), 0);
  EXPECT_EQ(pair.size(), 100u);
  EXPECT_EQ(merge(pair, 0.0, materials), 0);  // off
}

TEST(ParticleMerging, DifferentMaterialsVoidAndFailedParticlesNeverMerge) {
  const MaterialTable materials = two_gases();
  Particles other_material = lattice_with_pair(0.1);
  other_material.material[45] = 1;
  EXPECT_EQ(merge(other_material, 0.35, materials), 0);
  Particles with_void = lattice_with_pair(0.1);
  with_void.is_void[45] = 1;
  EXPECT_EQ(merge(with_void, 0.35, materials), 0);
  Particles failed = lattice_with_pair(0.1);
  failed.failed[44] = 1;
  EXPECT_EQ(merge(failed, 0.35, materials), 0);
}

}  // namespace
}  // namespace tessera
