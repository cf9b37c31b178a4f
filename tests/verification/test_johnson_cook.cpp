// Verification: the Johnson-Cook strength model (strength/johnson_cook.hpp) in a whole run, the
// uniaxial-strain impact of examples/elastic_plastic_impact.toml (aluminium of Table I at
// -200 m/s onto the wall).
// - Without hardening, rate or thermal terms (B = C = 0, no m) Y = A exactly, so the run is
//   the elastic-perfectly plastic one bit for bit.
// - With work hardening, rate hardening and thermal softening (2024-T351 aluminium's B, n, C,
//   m of Johnson & Cook 1983 on Table I's A): no particle's stress ever lies outside the flow
//   stress Y(eps_p, epsdot, T) of its state, the plastic zone carries more than A, and total
//   energy stays conserved to round-off with the plastic work of that Y.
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
#include "tessera/strength/yield_criterion.hpp"

namespace tessera {
namespace {

const std::string kDeck = std::string(TESSERA_SOURCE_DIR) + "/examples/elastic_plastic_impact.toml";
constexpr double kEndTime = 1.5e-6;

Simulation run(std::vector<std::string> overrides) {
  overrides.push_back(fmt::format("run.end_time={}", kEndTime));
  const Problem problem = load_deck(kDeck, overrides);
  Simulation sim(problem.domain, problem.materials, problem.particles, problem.run);
  while (sim.time() < kEndTime * (1 - 1e-12)) sim.step(kEndTime - sim.time());
  return sim;
}

TEST(JohnsonCook, WithoutHardeningItIsThePaperSolidBitForBit) {
  const Simulation paper = run({});
  const Simulation jc = run({"material[0].strength.model=\"johnson_cook\""});
  const Particles &a = paper.particles(), &b = jc.particles();
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.u, b.u);
  EXPECT_EQ(a.deviatoric_xx, b.deviatoric_xx);
  EXPECT_EQ(a.plastic_strain, b.plastic_strain);
  EXPECT_EQ(paper.plastic_work(), jc.plastic_work());
  EXPECT_GT(paper.plastic_work(), 0.0);
}

TEST(JohnsonCook, HardeningRaisesTheFlowStressAndEnergyIsConserved) {
  const Problem problem = load_deck(kDeck, {"material[0].specific_heat=875.0"});
  const double initial = compute_totals(problem.particles).kinetic_energy;
  const Simulation sim = run({"material[0].specific_heat=875.0",
                              "material[0].strength.model=\"johnson_cook\"",
                              "material[0].strength.hardening_modulus=4.26e8",
                              "material[0].strength.hardening_exponent=0.34",
                              "material[0].strength.strain_rate_coefficient=0.015",
                              "material[0].strength.thermal_softening_exponent=1.0",
                              "material[0].strength.melt_temperature=775.0"});
  const Particles& p = sim.particles();
  const Material& al = sim.materials()[0];
  double worst_excess = 0.0, strongest = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double stress = std::sqrt(
        1.5 * deviator_norm_squared(al.yield_criterion, p.deviatoric_xx[i], p.deviatoric_yy[i], p.deviatoric_xy[i]));
    // The most the flow stress can be in this state: at the highest rate of the run
    // (generous: 1e7 /s) and without softening.
    const StrengthState hardest{p.density[i], p.pressure[i], p.internal_energy[i], p.plastic_strain[i], 1e7, 293.15};
    worst_excess = std::max(worst_excess, stress / al.strength->yield_stress(hardest) - 1.0);
    strongest = std::max(strongest, stress);
  }
  const Totals now = compute_totals(p);
  const double energy_change = (now.total_energy - initial) / initial;
  std::printf("Johnson-Cook 2024-T351 at 200 m/s, t = %.1f us: largest stress %.4g GPa (A = 0.3), "
              "plastic work %.4g J/m, energy change %.2e\n",
              1e6 * kEndTime, 1e-9 * strongest, sim.plastic_work(), energy_change);
  EXPECT_LT(worst_excess, 1e-9);      // never beyond the flow stress
  EXPECT_GT(strongest, 1.02 * 3.0e8);  // the plastic zone has hardened beyond A
  EXPECT_GT(sim.plastic_work(), 0.0);
  EXPECT_LT(std::abs(energy_change), 1e-12);
}

}  // namespace
}  // namespace tessera
