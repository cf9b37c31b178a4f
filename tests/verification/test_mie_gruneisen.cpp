// Verification: the Mie-Grueneisen EOS in a whole run. The plate of
// examples/elastic_plastic_impact.toml, aluminium on the Mie-Grueneisen EOS (Table I's rho0,
// c0, s; Gamma0 = 2.0) and all but without strength (yield stress 1 Pa), strikes the rigid
// wall at 1 km/s. The wall is a symmetry plane: the gas behind the reflected shock is at rest
// with u_p = 1000 m/s relative to the plate, so by the jump conditions and U_s = c0 + s u_p:
//   U_s = 6666 m/s, p = rho0 U_s u_p = 18.565 GPa, rho = rho0 U_s / (U_s - u_p) = 3276.5 kg/m^3,
// and the shock runs away from the wall at U_s - u_p = 5666 m/s (22.66 mm at 4 us).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "tessera/diagnostics/totals.hpp"
#include "tessera/setup/deck.hpp"
#include "tessera/solver/simulation.hpp"

namespace tessera {
namespace {

constexpr double kRho0 = 2785.0, kC0 = 5328.0, kSlope = 1.338, kImpact = 1000.0;
constexpr double kEndTime = 4.0e-6;
const std::string kDeck = std::string(TESSERA_SOURCE_DIR) + "/examples/elastic_plastic_impact.toml";

struct ShockedSlab {
  double pressure, density, front;  // mean p and rho between 3 and 18 mm; front: last x with p > p/2
  double energy_change;             // relative
};

ShockedSlab strike(const std::string& eos) {
  std::vector<std::string> overrides = {
      fmt::format("run.end_time={}", kEndTime), "material[0].strength.yield_stress=1.0",
      fmt::format("region[0].velocity=[{}, 0.0]", -kImpact),
      fmt::format("material[0].eos=\"{}\"", eos)};
  const Problem problem = load_deck(kDeck, overrides);
  Simulation sim(problem.domain, problem.materials, problem.particles, problem.run);
  const double initial = compute_totals(sim.particles()).total_energy;
  while (sim.time() < kEndTime * (1 - 1e-12)) sim.step(kEndTime - sim.time());
  const Particles& p = sim.particles();
  ShockedSlab slab{0.0, 0.0, 0.0, 0.0};
  int n = 0;
  double p_max = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) p_max = std::max(p_max, p.pressure[i]);
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.x[i] > 0.003 && p.x[i] < 0.018) {
      slab.pressure += p.pressure[i];
      slab.density += p.density[i];
      ++n;
    }
    if (p.pressure[i] > 0.5 * p_max) slab.front = std::max(slab.front, p.x[i]);
  }
  slab.pressure /= n;
  slab.density /= n;
  slab.energy_change = (compute_totals(p).total_energy + sim.boundary_flow().total_energy() - initial) / initial;
  return slab;
}

TEST(MieGruneisen, APlateStrikingAWallReachesTheHugoniotState) {
  const double u_s = kC0 + kSlope * kImpact;
  const double p_exact = kRho0 * u_s * kImpact, rho_exact = kRho0 * u_s / (u_s - kImpact);
  const double front_exact = (u_s - kImpact) * kEndTime;
  ASSERT_NEAR(p_exact, 18.565e9, 1e6);
  const ShockedSlab mg = strike("mie_gruneisen");
  const ShockedSlab sg = strike("stiffened_gas");
  std::printf("1 km/s aluminium on a wall at 4 us: Mie-Grueneisen p %.4f GPa (exact %.4f), rho %.1f "
              "(exact %.1f), front %.2f mm (exact %.2f), energy change %.2e; the stiffened gas "
              "(gamma0 = 2.0, eq. 17) %.4f GPa, rho %.1f, front %.2f mm\n",
              1e-9 * mg.pressure, 1e-9 * p_exact, mg.density, rho_exact, 1e3 * mg.front,
              1e3 * front_exact, mg.energy_change, 1e-9 * sg.pressure, sg.density, 1e3 * sg.front);
  EXPECT_NEAR(mg.pressure, p_exact, 0.005 * p_exact);
  EXPECT_NEAR(mg.density, rho_exact, 0.005 * rho_exact);
  EXPECT_NEAR(mg.front, front_exact, 3e-4);  // three lattice spacings: the smeared front
  EXPECT_LT(std::abs(mg.energy_change), 1e-12);
}

}  // namespace
}  // namespace tessera
