// The first masses (solver/initial_masses.hpp, docs/method.md "Initial masses"): density x the
// first cell's area; a material whose first cells hold another mass than its lattice's (a
// lattice beside it out of line, or of another spacing) is reported.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "tessera/eos/stiffened_gas.hpp"
#include "tessera/solver/initial_masses.hpp"
#include "tessera/solver/simulation.hpp"

namespace tessera {
namespace {

constexpr double kRho0 = 2785.0;

MaterialTable aluminium_and_void() {
  auto eos = std::make_shared<StiffenedGas>(kRho0, 5328.0, 2.0, 1.338,
                                            -std::numeric_limits<double>::infinity());
  return {fluid_material("aluminium", eos), fluid_material("void", eos)};
}

// A 4 x 4 block of aluminium at spacing h, its points at (i + 1/2) h from its corner (0, 0), in a
// 12 x 12 box of void at the same spacing whose points lie at (offset + k h): offset h/2 lines the
// void up with the block, offset 0 puts void points on the block's edges (those are dropped, as
// the fill rule gives them to the block), so the nearest void lies a whole h outside and the
// faces h/4 beyond the block's edges. Every particle carries its lattice cell's mass, kRho0 h^2.
Particles block_in_void(double h, double void_offset) {
  Particles p;
  const int n = static_cast<int>(std::lround(4.0 / h));
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      p.add((i + 0.5) * h, (j + 0.5) * h, 0.0, 0.0, kRho0 * h * h, kRho0, 0.0, 0, false);
  const int m = static_cast<int>(std::lround(12.0 / h));
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < m; ++i) {
      const double x = -4.0 + void_offset + i * h, y = -4.0 + void_offset + j * h;
      if (x <= -4.0 || y <= -4.0 || x >= 8.0 || y >= 8.0) continue;
      if (x >= 0.0 && x <= 4.0 && y >= 0.0 && y <= 4.0) continue;
      p.add(x, y, 0.0, 0.0, kRho0 * h * h, kRho0, 0.0, 1, true);
    }
  return p;
}

double material_mass(const Particles& p) {
  double mass = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (!p.is_void[i]) mass += p.mass[i];
  return mass;
}

const Domain kBox{-4.0, 8.0, -4.0, 8.0};

// Lattices that line up: the first cells are the lattice's, every mass is kRho0 h^2 to
// round-off and nothing is reported.
TEST(InitialMasses, LatticesThatLineUpGiveTheLatticeMasses) {
  const double h = 0.25;
  const Simulation sim(kBox, aluminium_and_void(), block_in_void(h, 0.5 * h), RunControl{});
  for (std::size_t i = 0; i < sim.particles().size(); ++i) {
    if (sim.particles().is_void[i]) continue;
    ASSERT_NEAR(sim.particles().mass[i], kRho0 * h * h, 1e-12 * kRho0 * h * h);
  }
  EXPECT_NEAR(material_mass(sim.particles()), kRho0 * 16.0, 1e-12 * kRho0 * 16.0);
  EXPECT_TRUE(sim.lattice_mass_departures().empty());
}

// Void half a spacing out of line with the block: the faces lie h/4 beyond its edges, so the
// block's first cells hold (4 + h/2)^2 / 16 - 1 = 6.3 % more than density x its area (the corner
// cells, whose diagonal void neighbours are nearer, make it a little less), and that is
// reported: material 0, its mass from the cells against kRho0 x 16.
TEST(InitialMasses, VoidOutOfLineWithABodyIsReported) {
  const double h = 0.25;
  const Simulation sim(kBox, aluminium_and_void(), block_in_void(h, 0.0), RunControl{});
  const double exact = kRho0 * 16.0;
  EXPECT_NEAR(material_mass(sim.particles()) / exact - 1.0, std::pow(1.0 + h / 8.0, 2) - 1.0, 2e-3);
  ASSERT_EQ(sim.lattice_mass_departures().size(), 1u);
  const LatticeMassDeparture& d = sim.lattice_mass_departures()[0];
  EXPECT_EQ(d.material, 0);
  EXPECT_NEAR(d.lattice_mass, exact, 1e-12 * exact);
  EXPECT_NEAR(d.mesh_mass, material_mass(sim.particles()), 1e-12 * exact);
  EXPECT_GT(d.relative(), kLatticeMassTolerance);
}

}  // namespace
}  // namespace tessera
