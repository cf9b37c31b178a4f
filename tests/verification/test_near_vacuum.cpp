// Verification: two rarefactions leaving a near vacuum. Toro's test 2, the "123 problem" (Riemann
// Solvers and Numerical Methods for Fluid Dynamics, table 4.1): ideal gas, gamma = 1.4,
// (rho, u, p) = (1, -2, 0.4) | (1, 2, 0.4) at x = 0.5, t = 0.15 s, in the channel [0, 1] x
// [0, 0.05] with walls along it and outflow ends (the gas streams out through them), square
// lattice spacing 0.0025 (8,000 particles), MUSCL, CFL 0.3. Exact: p* = 0.00189, u* = 0, the
// middle density 0.02185; the rarefactions' heads at x = 0.5 -+ 0.412, their tails at
// 0.5 -+ 0.075.
//
// A Lagrangian gas spreads its particles thin in the middle: each cell there holds a large
// volume, and its internal energy, the difference of the total and the kinetic energy, is the
// small difference of two large ones. The test holds the density to the exact profile, keeps
// every cell's density and internal energy positive, and the flow one-dimensional.
//
// What it does not hold (a known limit, docs/method.md, "Particle motion"): the middle. The
// exact flow keeps about one column's mass between the rarefactions' tails; here the innermost
// columns end 0.144 m from the middle (observed) and the empty middle goes to the Voronoi cells
// of those two columns (V_ERR, eq. 46, about +190 %). The second-order reconstruction empties
// the innermost cells in the first 5 ms, before their pressure has slowed them; at first order
// they come to rest 0.062 m from the middle, as the exact flow's fluid does.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "tessera/riemann/exact_riemann.hpp"
#include "tessera/setup/deck.hpp"
#include "tessera/solver/simulation.hpp"

namespace tessera {
namespace {

constexpr double kEndTime = 0.15;   // [s]
constexpr double kDiaphragm = 0.5;  // [m]

TEST(NearVacuum, TorosTest2KeepsTheRarefiedMiddlePositiveAndOnTheExactProfile) {
  const ExactRiemannProblem exact({1.0, -2.0, 0.4}, {1.0, 2.0, 0.4}, 1.4);
  ASSERT_NEAR(exact.star_pressure(), 0.00189, 1e-5);
  ASSERT_NEAR(exact.star_velocity(), 0.0, 1e-12);
  const double rho_middle = exact.sample(0.0).density;
  ASSERT_NEAR(rho_middle, 0.02185, 1e-4);

  std::vector<std::string> overrides = {
      "run.end_time=0.15", "run.cfl=0.3", "run.reconstruction=\"muscl\"",
      "domain.boundaries.x_min=\"outflow\"", "domain.boundaries.x_max=\"outflow\""};
  for (int r = 0; r < 2; ++r) {
    overrides.push_back("region[" + std::to_string(r) + "].spacing=0.0025");
    overrides.push_back("region[" + std::to_string(r) + "].density=1.0");
    overrides.push_back("region[" + std::to_string(r) + "].pressure=0.4");
  }
  overrides.push_back("region[0].velocity=[-2.0, 0.0]");
  overrides.push_back("region[1].velocity=[2.0, 0.0]");
  const Problem problem =
      load_deck(std::filesystem::path(TESSERA_SOURCE_DIR) / "examples" / "sod.toml", overrides);
  Simulation sim(problem.domain, problem.materials, problem.particles, problem.run);
  while (sim.time() < kEndTime * (1.0 - 1e-12)) sim.step(kEndTime - sim.time());
  const Particles& p = sim.particles();

  double l1 = 0.0, volume = 0.0, fastest_v = 0.0, lowest_energy = 1e300, lowest_density = 1e300;
  double nearest_middle = 1e300;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double rho_exact = exact.sample((p.x[i] - kDiaphragm) / kEndTime).density;
    l1 += std::abs(p.density[i] - rho_exact) * p.volume(i);
    volume += p.volume(i);
    fastest_v = std::max(fastest_v, std::abs(p.v[i]));
    lowest_energy = std::min(lowest_energy, p.internal_energy[i]);
    lowest_density = std::min(lowest_density, p.density[i]);
    nearest_middle = std::min(nearest_middle, std::abs(p.x[i] - kDiaphragm));
  }
  // Mean |rho - rho_exact| over the gas's volume, as a fraction of the density range.
  const double l1_fraction = l1 / volume / (1.0 - rho_middle);
  std::printf("Toro 2: %zu particles left, L1(rho) %.3f%% of the range, nearest particle %.3f m "
              "from the middle, lowest density %.4g (exact middle %.5f), lowest internal energy "
              "%.4g J/kg, max |v| %.3g m/s\n",
              p.size(), 100.0 * l1_fraction, nearest_middle, lowest_density, rho_middle,
              lowest_energy, fastest_v);
  EXPECT_LT(l1_fraction, 0.02);  // observed 1.12 %
  EXPECT_GT(lowest_density, 0.0);
  // The exact middle state has e = p / ((gamma - 1) rho) = 0.216 J/kg; observed 0.34.
  EXPECT_GT(lowest_energy, 0.0);
  // One-dimensional: the stretched cells next to the middle grow a transverse velocity from
  // round-off, 1.7e-4 m/s by 0.15 s (observed; 4.6e-10 m/s at spacing 0.005); the bound is 1e-3
  // of the flow speed.
  EXPECT_LT(fastest_v, 2e-3);
  EXPECT_NEAR(sim.time(), kEndTime, 1e-12);
}

}  // namespace
}  // namespace tessera
