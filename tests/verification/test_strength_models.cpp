// Verification: the hardening strength models, Johnson-Cook (strength/johnson_cook.hpp) and
// Steinberg-Guinan (strength/steinberg_guinan.hpp), in a whole run, the uniaxial-strain impact
// of examples/elastic_plastic_impact.toml (aluminium of Table I at -200 m/s onto the wall).
// Johnson-Cook:
// - Without hardening, rate or thermal terms (B = C = 0, no m) Y = A exactly, so the run is
//   the elastic-perfectly plastic one bit for bit.
// - With work hardening, rate hardening and thermal softening (2024-T351 aluminium's B, n, C,
//   m of Johnson & Cook 1983 on Table I's A): no particle's stress ever lies outside the flow
//   stress Y(eps_p, epsdot, T) of its state, the plastic zone carries more than A, and total
//   energy stays conserved to round-off with the plastic work of that Y.
// - With work hardening alone the run's plastic work is the sum of V times the integral of
//   Y d(eps_p) over each particle's plastic strain.
// Steinberg-Guinan:
// - With no hardening, pressure or thermal terms Y = Y0 and G = G0 exactly: the run is the
//   elastic-perfectly plastic one bit for bit.
// - With 6061-T6's beta, n, Y_max, G'_p/G0 and G'_T/G0 (Steinberg, Cochran & Guinan 1980) on
//   Table I's G0 and Y0: behind the plastic wave every particle that flows carries the
//   closed-form flow stress of its own state (less one step's hardening),
//   Y0 (1 + beta eps_p)^n (1 + (Y'_p/Y0) p eta^(-1/3) + (G'_T/G0)(T - T_ref)), evaluated here
//   from the formula and not through the model; the pressure term lifts it above Y0; total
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

// Without its hardening terms a model is the paper's elastic-perfectly plastic solid, bit for bit.
class WithoutItsTerms : public ::testing::TestWithParam<const char*> {};

TEST_P(WithoutItsTerms, AModelIsThePaperSolidBitForBit) {
  const Simulation paper = run({});
  const Simulation model = run({fmt::format("material[0].strength.model=\"{}\"", GetParam())});
  const Particles &a = paper.particles(), &b = model.particles();
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.u, b.u);
  EXPECT_EQ(a.deviatoric_xx, b.deviatoric_xx);
  EXPECT_EQ(a.plastic_strain, b.plastic_strain);
  EXPECT_EQ(paper.plastic_work(), model.plastic_work());
  EXPECT_GT(paper.plastic_work(), 0.0);
}

INSTANTIATE_TEST_SUITE_P(StrengthModels, WithoutItsTerms,
                         ::testing::Values("johnson_cook", "steinberg_guinan"),
                         [](const auto& info) { return std::string(info.param); });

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

// With work hardening alone, Y = A + B eps_p^n, the run's plastic work is the sum over the
// particles of their volume times the integral of Y d(eps_p) up to their plastic strain,
// A eps_p + B eps_p^(n+1) / (n+1), within two effects of a few tenths of a percent each: the
// return takes the flow stress of the step's start (explicit in eps_p, docs/method.md "Strength
// models"), which counts a step's hardening short (the run's work lower), and the volumes are
// taken at the end, after the plastic wave compressed each particle by up to 3 % (200 m/s
// against the 5.3 km/s bulk wave; the sum lower). Observed 0.9955. The perfectly plastic
// estimate A eps_p would be 26 % short.
TEST(JohnsonCook, PlasticWorkIsTheIntegralOfTheFlowStressOverThePlasticStrain) {
  constexpr double kA = 3.0e8, kB = 4.26e8, kN = 0.34;
  const Simulation sim = run({"material[0].strength.model=\"johnson_cook\"",
                              fmt::format("material[0].strength.hardening_modulus={}", kB),
                              fmt::format("material[0].strength.hardening_exponent={}", kN)});
  const Particles& p = sim.particles();
  double integral = 0.0, perfectly_plastic = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double eps = p.plastic_strain[i], volume = p.mass[i] / p.density[i];
    integral += volume * (kA * eps + kB * std::pow(eps, kN + 1.0) / (kN + 1.0));
    perfectly_plastic += volume * kA * eps;
  }
  std::printf("Johnson-Cook, hardening alone: plastic work %.6g J/m, sum of V int Y d(eps_p) %.6g "
              "J/m (ratio %.4f; A eps_p alone %.4f)\n",
              sim.plastic_work(), integral, sim.plastic_work() / integral,
              sim.plastic_work() / perfectly_plastic);
  ASSERT_GT(integral, 0.0);
  EXPECT_GT(sim.plastic_work() / integral, 0.98);
  EXPECT_LT(sim.plastic_work() / integral, 1.03);
  EXPECT_GT(sim.plastic_work() / perfectly_plastic, 1.1);  // the hardening's work is counted
}

TEST(SteinbergGuinan, FlowingParticlesCarryTheClosedFormFlowStressOfTheirState) {
  constexpr double kY0 = 3.0e8, kBeta = 125.0, kN = 0.1, kYmax = 6.8e8;
  constexpr double kPressure = 6.52e-11, kThermal = -6.16e-4, kRho0 = 2785.0, kRoom = 293.15;
  const std::vector<std::string> sg = {
      "material[0].specific_heat=875.0",
      "material[0].strength.model=\"steinberg_guinan\"",
      fmt::format("material[0].strength.hardening_coefficient={}", kBeta),
      fmt::format("material[0].strength.hardening_exponent={}", kN),
      fmt::format("material[0].strength.max_yield_stress={}", kYmax),
      fmt::format("material[0].strength.pressure_coefficient={}", kPressure),
      fmt::format("material[0].strength.temperature_coefficient={}", kThermal)};
  const Problem problem = load_deck(kDeck, {"material[0].specific_heat=875.0"});
  const double initial = compute_totals(problem.particles).kinetic_energy;
  const Simulation sim = run(sg);
  const Particles& p = sim.particles();
  const Material& al = sim.materials()[0];
  double highest_ratio = 0.0, lowest_plateau_ratio = 2.0, strongest = 0.0, largest_strain = 0.0;
  int flowing = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    // Behind the plastic wave (the first 2 mm from the wall, reached by 1 us).
    if (p.x[i] > 0.002 || p.plastic_strain[i] <= 0.0) continue;
    const double temperature = al.temperature_of(p.density[i], p.internal_energy[i]);
    const double flow =
        std::min(kY0 * std::pow(1.0 + kBeta * p.plastic_strain[i], kN), kYmax) *
        (1.0 + kPressure * p.pressure[i] * std::cbrt(kRho0 / p.density[i]) + kThermal * (temperature - kRoom));
    const double stress = std::sqrt(
        1.5 * deviator_norm_squared(al.yield_criterion, p.deviatoric_xx[i], p.deviatoric_yy[i], p.deviatoric_xy[i]));
    highest_ratio = std::max(highest_ratio, stress / flow);
    // The plateau, away from the impact's first cells at the wall (which flowed more in the
    // first steps and then unloaded a little).
    if (p.x[i] > 0.0005) lowest_plateau_ratio = std::min(lowest_plateau_ratio, stress / flow);
    strongest = std::max(strongest, stress);
    largest_strain = std::max(largest_strain, p.plastic_strain[i]);
    ++flowing;
  }
  const Totals now = compute_totals(p);
  const double energy_change = (now.total_energy - initial) / initial;
  std::printf("Steinberg-Guinan (6061-T6 terms) at 200 m/s, t = %.1f us: %d particles flowing "
              "behind the plastic wave, stress / closed-form Y at most %.6f, in the plateau at least "
              "%.6f, largest stress "
              "%.4g GPa (Y0 = 0.3), largest eps_p %.4f, plastic work %.4g J/m, energy change %.2e\n",
              1e6 * kEndTime, flowing, highest_ratio, lowest_plateau_ratio, 1e-9 * strongest, largest_strain, sim.plastic_work(),
              energy_change);
  ASSERT_GT(flowing, 30);
  // Never beyond the flow stress of its state; in the plateau on it, less the hardening of the
  // last step that flowed (the return is explicit in eps_p: docs/method.md, "Strength models").
  EXPECT_LT(highest_ratio, 1.0 + 1e-9);
  EXPECT_GT(lowest_plateau_ratio, 0.985);
  EXPECT_GT(strongest, 1.1 * kY0);  // hardened and pressure-hardened beyond Y0
  EXPECT_GT(sim.plastic_work(), 0.0);
  EXPECT_LT(std::abs(energy_change), 1e-12);
}

}  // namespace
}  // namespace tessera
