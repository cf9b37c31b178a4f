// Verification: the Mie-Grueneisen EOS in whole runs.
// The plate of examples/elastic_plastic_impact.toml, aluminium on the Mie-Grueneisen EOS
// (Table I's rho0, c0, s; Gamma0 = 2.0) and all but without strength (yield stress 1 Pa),
// strikes the rigid wall at u_p. The wall is a symmetry plane: the material behind the
// reflected shock is at rest, u_p relative to the plate, so by the jump conditions and
// U_s = c0 + s u_p: p = rho0 U_s u_p, rho = rho0 U_s / (U_s - u_p) (at 1 km/s: U_s = 6666 m/s,
// 18.565 GPa, 3276.5 kg/m^3), and the shock runs away from the wall at U_s - u_p.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <utility>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "tessera/diagnostics/totals.hpp"
#include "tessera/setup/deck.hpp"
#include "tessera/solver/simulation.hpp"

namespace tessera {
namespace {

constexpr double kRho0 = 2785.0, kC0 = 5328.0, kSlope = 1.338;
constexpr double kEndTime = 2.0e-6;
constexpr double kSpacing = 1e-4;  // the deck's lattice
const std::string kDeck = std::string(TESSERA_SOURCE_DIR) + "/examples/elastic_plastic_impact.toml";

struct ShockedSlab {
  double pressure, density;  // means over the middle of the shocked slab
  double front_early, front;  // the last x with p > p_max/2 at half the end time and at its end
  double energy_change;       // relative, what went through the wall counted
};

// The plate at `impact` m/s onto the wall; the shocked slab's middle third at the end.
ShockedSlab strike(const std::string& eos, double impact) {
  std::vector<std::string> overrides = {
      fmt::format("run.end_time={}", kEndTime), "material[0].strength.yield_stress=1.0",
      fmt::format("region[0].velocity=[{}, 0.0]", -impact),
      fmt::format("material[0].eos=\"{}\"", eos)};
  const Problem problem = load_deck(kDeck, overrides);
  Simulation sim(problem.domain, problem.materials, problem.particles, problem.run);
  const double initial = compute_totals(sim.particles()).total_energy;
  // Where the column-mean pressure last crosses half its largest value (between columns,
  // linearly): the shock's position to a fraction of a spacing.
  auto front = [&] {
    const Particles& p = sim.particles();
    std::map<long, std::pair<double, int>> columns;
    for (std::size_t i = 0; i < p.size(); ++i) {
      auto& c = columns[std::lround(p.x[i] / kSpacing - 0.5)];
      c.first += p.pressure[i];
      c.second += 1;
    }
    double p_max = 0.0;
    for (const auto& [k, c] : columns) p_max = std::max(p_max, c.first / c.second);
    const double half = 0.5 * p_max;
    for (auto it = columns.rbegin(); std::next(it) != columns.rend(); ++it) {
      const auto inner = std::next(it);
      const double outer_p = it->second.first / it->second.second;
      const double inner_p = inner->second.first / inner->second.second;
      if (inner_p >= half && outer_p < half)
        return (inner->first + 0.5 + (inner_p - half) / (inner_p - outer_p) * (it->first - inner->first)) * kSpacing;
    }
    return 0.0;
  };
  ShockedSlab slab{0.0, 0.0, 0.0, 0.0, 0.0};
  while (sim.time() < 0.5 * kEndTime * (1 - 1e-12)) sim.step(0.5 * kEndTime - sim.time());
  slab.front_early = front();
  while (sim.time() < kEndTime * (1 - 1e-12)) sim.step(kEndTime - sim.time());
  slab.front = front();
  const Particles& p = sim.particles();
  int n = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.x[i] > slab.front / 3.0 && p.x[i] < 2.0 * slab.front / 3.0) {
      slab.pressure += p.pressure[i];
      slab.density += p.density[i];
      ++n;
    }
  }
  slab.pressure /= n;
  slab.density /= n;
  slab.energy_change =
      (compute_totals(p).total_energy + sim.boundary_flow().total_energy() - initial) / initial;
  return slab;
}

class WallStrike : public ::testing::TestWithParam<double> {};

// At 500, 1000 and 2000 m/s: the shock runs into the plate at U_s = c0 + s u_p relative to the
// material ahead (measured between 1 and 2 us, plus the plate's speed) within 0.5 %, with the
// jump conditions' pressure and density behind it.
TEST_P(WallStrike, TheShockIsOnTheLinearHugoniot) {
  const double impact = GetParam();
  const double u_s = kC0 + kSlope * impact;
  const double p_exact = kRho0 * u_s * impact, rho_exact = kRho0 * u_s / (u_s - impact);
  const ShockedSlab mg = strike("mie_gruneisen", impact);
  const double u_s_measured = (mg.front - mg.front_early) / (0.5 * kEndTime) + impact;
  std::printf("%.0f m/s aluminium on a wall (Mie-Grueneisen): U_s %.1f m/s (exact %.1f), p %.4f "
              "GPa (exact %.4f), rho %.1f (exact %.1f), energy change %.2e\n",
              impact, u_s_measured, u_s, 1e-9 * mg.pressure, 1e-9 * p_exact, mg.density,
              rho_exact, mg.energy_change);
  EXPECT_NEAR(u_s_measured, u_s, 0.005 * u_s);
  EXPECT_NEAR(mg.pressure, p_exact, 0.005 * p_exact);
  EXPECT_NEAR(mg.density, rho_exact, 0.005 * rho_exact);
  EXPECT_LT(std::abs(mg.energy_change), 1e-12);
}

INSTANTIATE_TEST_SUITE_P(Speeds, WallStrike, ::testing::Values(500.0, 1000.0, 2000.0),
                         [](const auto& info) { return fmt::format("{:.0f}", info.param); });

// The paper's low-velocity impact (section 4.3) at 19,200 particles, probe 1 (1.8125 mm into
// the target): the pressure and density behind the first shock, over the 0.15 us after it
// arrives, with Table I's aluminium on the stiffened gas (as the paper ran it) and on the
// Mie-Grueneisen EOS (as AUTODYN did). The paper puts its 2.4 % pressure and 2.1 % density
// differences from AUTODYN at probe 1 down to the EOS.
TEST(MieGruneisen, LowVelocityImpactProbeOneAgainstTheStiffenedGas) {
  struct Plateau {
    double pressure, density;
  };
  auto probe_one = [](const std::string& library) {
    std::vector<std::string> overrides = {
        fmt::format("material[0].library=\"{}\"", library),
        fmt::format("material[1].library=\"{}\"", library), "run.mesh_rebuild_every=3",
        "run.end_time=0.6e-6"};
    for (int r = 0; r < 3; ++r) overrides.push_back(fmt::format("region[{}].spacing=0.00025", r));
    const Problem problem =
        load_deck(std::string(TESSERA_SOURCE_DIR) + "/examples/lv_impact.toml", overrides);
    // Probe 1's particle: the target particle nearest (7 + 1.8125 mm, 0).
    Simulation sim(problem.domain, problem.materials, problem.particles, problem.run);
    const Particles& start = sim.particles();
    long id = -1;
    double nearest = 1e300;
    for (std::size_t i = 0; i < start.size(); ++i) {
      const double d = std::hypot(start.x[i] - 0.0088125, start.y[i]);
      if (!start.is_void[i] && d < nearest) {
        nearest = d;
        id = start.id[i];
      }
    }
    std::vector<std::pair<double, Plateau>> history;
    while (sim.time() < 0.6e-6 * (1 - 1e-12)) {
      sim.step(0.6e-6 - sim.time());
      const Particles& p = sim.particles();
      for (std::size_t i = 0; i < p.size(); ++i)
        if (p.id[i] == id) history.push_back({sim.time(), {p.pressure[i], p.density[i]}});
    }
    double p_max = 0.0;
    for (const auto& [t, s] : history) p_max = std::max(p_max, s.pressure);
    double arrival = 0.0;
    for (const auto& [t, s] : history)
      if (s.pressure > 0.95 * p_max) {
        arrival = t;
        break;
      }
    Plateau mean{0.0, 0.0};
    int n = 0;
    for (const auto& [t, s] : history)
      if (t >= arrival && t <= arrival + 0.15e-6) {
        mean.pressure += s.pressure;
        mean.density += s.density;
        ++n;
      }
    return Plateau{mean.pressure / n, mean.density / n};
  };
  const Plateau sg = probe_one("aluminium"), mg = probe_one("aluminium_mie_gruneisen");
  const double dp = (mg.pressure - sg.pressure) / sg.pressure;
  const double drho = (mg.density - sg.density) / sg.density;
  std::printf("Low-velocity impact, probe 1 behind the first shock: stiffened gas %.4f GPa, %.1f "
              "kg/m^3; Mie-Grueneisen %.4f GPa, %.1f kg/m^3: %+.2f %% in pressure, %+.2f %% in "
              "density (paper, free-Lagrange against AUTODYN: 2.4 %%, 2.1 %%)\n",
              1e-9 * sg.pressure, sg.density, 1e-9 * mg.pressure, mg.density, 100 * dp, 100 * drho);
  // The EOS accounts for the pressure difference (2.4 % +- 1 %), not for the density one.
  EXPECT_GT(dp, 0.014);
  EXPECT_LT(dp, 0.034);
  EXPECT_LT(std::abs(drho), 0.005);
}

}  // namespace
}  // namespace tessera
