// Verification: the cylindrical Sedov-Taylor blast wave (examples/sedov.toml) against the
// self-similar solution, on the quarter plane x, y > 0 (the reflective walls on the axes are the
// mirror planes of the full problem).
//
// Energy E0 per metre of depth released at the origin of a cold gas (rho0 = 1, gamma = 1.4):
// the shock is at R(t) = xi0 (E0 t^2 / rho0)^(1/4) with the density jumping from rho0 to
// (gamma + 1)/(gamma - 1) rho0 = 6 rho0. xi0 = alpha^(-1/4), where alpha = E0 t^2 / (rho0 R^4)
// is the energy integral of the similarity solution,
//   alpha = delta^2 * 2 pi int_0^1 (g f^2 / 2 + h / (gamma - 1)) xi dxi,  delta = 1/2,
// with u = R' f(xi), rho = rho0 g(xi), p = rho0 R'^2 h(xi) integrated inward from the strong-
// shock state f = h = 2/(gamma + 1), g = (gamma + 1)/(gamma - 1). Integrating those ODEs (RK4,
// 2e5 steps) gives alpha = 0.98407, xi0 = 1.00402 for gamma = 1.4 in cylindrical geometry, in
// agreement with Kamm & Timmes (LA-UR-07-2849, alpha = 0.9840); the same integration gives the
// classic spherical values alpha = 0.851, xi0 = 1.033 (Taylor 1950) as a check.
#include <gtest/gtest.h>

#include <algorithm>
#include <utility>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <numbers>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "tessera/diagnostics/totals.hpp"
#include "tessera/run/step_slowdown.hpp"
#include "tessera/setup/deck.hpp"
#include "tessera/solver/simulation.hpp"

namespace tessera {
namespace {

constexpr double kGamma = 1.4;
constexpr double kXi0 = 1.00402;           // cylindrical, gamma = 1.4 (see above)
constexpr double kAmbientDensity = 1.0;    // [kg/m^3]
constexpr double kAmbientPressure = 1e-5;  // [Pa]
constexpr double kPostShockDensity = (kGamma + 1.0) / (kGamma - 1.0) * kAmbientDensity;

// Shock radius in each of n_bins equal angular bins of [0, 90 deg]: the particle densities are
// averaged over radial shells of width dr, and the shock is where that profile, coming in from
// outside, first crosses the middle of the exact jump, (rho0 + 6 rho0) / 2, interpolated
// linearly between shell centres.
std::vector<double> shock_radius_by_angle(const Particles& p, int n_bins, double dr) {
  const double middle = 0.5 * (kAmbientDensity + kPostShockDensity);
  std::vector<std::map<int, std::pair<double, int>>> shells(n_bins);  // shell -> (sum rho, count)
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double angle = std::atan2(p.y[i], p.x[i]);
    const int bin = std::clamp(static_cast<int>(angle / (0.5 * std::numbers::pi) * n_bins), 0,
                               n_bins - 1);
    auto& shell = shells[bin][static_cast<int>(std::hypot(p.x[i], p.y[i]) / dr)];
    shell.first += p.density[i];
    ++shell.second;
  }
  std::vector<double> radius(n_bins, 0.0);
  for (int b = 0; b < n_bins; ++b) {
    std::vector<std::pair<double, double>> profile;  // (r, mean rho), inward
    for (auto it = shells[b].rbegin(); it != shells[b].rend(); ++it)
      profile.emplace_back((it->first + 0.5) * dr, it->second.first / it->second.second);
    for (std::size_t k = 1; k < profile.size(); ++k) {
      const auto [r_out, rho_out] = profile[k - 1];
      const auto [r_in, rho_in] = profile[k];
      if (rho_out < middle && rho_in >= middle) {
        radius[b] = r_in + (r_out - r_in) * (rho_in - middle) / (rho_in - rho_out);
        break;
      }
    }
    EXPECT_GT(radius[b], 0.0) << "no shock found in angular bin " << b;
  }
  return radius;
}

TEST(BlastVerification, SedovShockRadiusIsotropyAndEnergy) {
  // Resolution: h = 0.0125 m (6400 particles in the quarter), so R(0.5 s) = 0.80 m is 64 cells;
  // the charge is the circle r = 4h (16 particles in the quarter) at the deck's pressure. At the
  // deck's own h = 0.02 m (R = 35 cells) the code gives a mean radius within 0.3% but an angular
  // spread of 2.0%, too close to the 2% bound; at h = 0.01 the spread is 1.3%. The charge radius
  // must be a whole number of lattice steps so that its lattice coincides with the ambient one.
  const double h = 0.0125;
  const Problem problem = load_deck(
      std::filesystem::path(TESSERA_SOURCE_DIR) / "examples" / "sedov.toml",
      {"domain.x_min=0", "domain.y_min=0", "region[0].x_min=0", "region[0].y_min=0",
       fmt::format("region[0].spacing={}", h), fmt::format("region[1].spacing={}", h),
       fmt::format("region[1].radius={}", 4 * h)});
  const double end_time = problem.run.end_time;
  ASSERT_DOUBLE_EQ(end_time, 0.5);
  ASSERT_DOUBLE_EQ(problem.particles.density.front(), kAmbientDensity);

  Simulation sim(problem.domain, problem.materials, problem.particles, problem.run);
  const Totals start = compute_totals(sim.particles());
  // The blast energy of the full plane: four quarters, less the cold gas's own internal energy
  // (1e-4 of the total; the similarity solution takes the ambient as cold).
  const double ambient_energy =
      kAmbientPressure / (kGamma - 1.0) * problem.domain.area();
  const double blast_energy = 4.0 * (start.total_energy - ambient_energy);
  while (sim.time() < end_time * (1.0 - 1e-12)) sim.step(end_time - sim.time());
  const Totals end = compute_totals(sim.particles());
  const Particles& p = sim.particles();

  const double exact_radius =
      kXi0 * std::pow(blast_energy * end_time * end_time / kAmbientDensity, 0.25);
  const double shock_speed = 0.5 * exact_radius / end_time;  // R ~ t^(1/2)
  // Strong-shock similarity needs p0 << post-shock pressure 2 rho0 D^2 / (gamma + 1).
  ASSERT_LT(kAmbientPressure, 1e-3 * 2.0 * kAmbientDensity * shock_speed * shock_speed / (kGamma + 1.0));
  ASSERT_LT(1.1 * exact_radius, problem.domain.x_max);  // the shock is still inside the box

  constexpr int kBins = 9;  // 10 degrees each: a 0.14 m arc, 11 lattice steps, at the shock
  const std::vector<double> radius = shock_radius_by_angle(p, kBins, 0.5 * h);
  double mean = 0.0;
  for (const double r : radius) mean += r / kBins;
  const double spread = (*std::max_element(radius.begin(), radius.end()) -
                         *std::min_element(radius.begin(), radius.end())) / mean;
  // The problem is symmetric about the diagonal, so R(theta) = R(90 deg - theta).
  double mirror = 0.0;
  for (int b = 0; b < kBins; ++b)
    mirror = std::max(mirror, std::abs(radius[b] - radius[kBins - 1 - b]) / mean);
  std::printf("Sedov h = %.4f, %zu particles, %ld steps: E0 = %.5f J/m, exact R = %.5f m\n", h,
              p.size(), sim.step_count(), blast_energy, exact_radius);
  for (int b = 0; b < kBins; ++b)
    std::printf("  %2d-%2d deg: R = %.5f m (%+.2f%%)\n", 90 * b / kBins, 90 * (b + 1) / kBins,
                radius[b], 100.0 * (radius[b] / exact_radius - 1.0));
  std::printf("Sedov mean R = %.5f m (%+.2f%% of exact), spread (max - min)/mean = %.2f%%, "
              "mirror asymmetry about the diagonal %.2f%%\n",
              mean, 100.0 * (mean / exact_radius - 1.0), 100.0 * spread, 100.0 * mirror);
  std::printf("Sedov energy change %.3g (relative), mass change %.3g\n",
              (end.total_energy - start.total_energy) / start.total_energy,
              (end.mass - start.mass) / start.mass);

  // The shock position follows from energy conservation through xi0: a conservative scheme
  // with the right shock jump puts the half-height point of a 2-3 cell wide shock within ~1 cell
  // (1.6% of R here) of R; the observed mean is within 0.1%.
  EXPECT_NEAR(mean, exact_radius, 0.02 * exact_radius);
  // On the square lattice the shock runs a little ahead along the lattice axes and lags along
  // the diagonal (observed 1.6% here, 2.0% at h = 0.02, 1.3% at h = 0.01): a lattice imprint
  // that shrinks with resolution. 2% is the bound for a round blast at this resolution.
  EXPECT_LT(spread, 0.02);
  // Mirror symmetry about the diagonal is exact in exact arithmetic; the observed 0.2% comes
  // from round-off amplified by limiter switches. A broken symmetry shows up as percents.
  EXPECT_LT(mirror, 0.01);
  // Closed box, conservative fluxes: total energy to round-off, mass exactly.
  EXPECT_EQ(end.mass, start.mass);
  EXPECT_NEAR(end.total_energy, start.total_energy, 1e-12 * start.total_energy);
  // Nothing runs ahead of the shock: the cold gas outside 1.1 R is still at rest (its own
  // sound speed, 0.004 m/s, carries no signal that far in 0.5 s).
  double fastest_ahead = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (std::hypot(p.x[i], p.y[i]) > 1.1 * exact_radius)
      fastest_ahead = std::max(fastest_ahead, std::hypot(p.u[i], p.v[i]));
  std::printf("Sedov max speed ahead of the shock (r > 1.1 R): %.3g m/s (shock speed %.3f m/s)\n",
              fastest_ahead, shock_speed);
  EXPECT_LT(fastest_ahead, 1e-3 * shock_speed);
}

// The blast of examples/blast.toml (the `make demo` run before the impact): a 10:1 blast in a
// closed box of air meets a heavy gas cylinder. It has to reach its end time, with mass exact
// and total energy to round-off in the closed box, and the cylinder compressed by the blast's
// shock beyond its initial 5 kg/m^3; so has the same blast at 100:1, which stopped at 0.042 s
// with a particle squeezed onto the bottom wall until the wall standoff (docs/method.md,
// "Particle motion").
// Runs an example deck to its end time and checks that it got there with mass exact and total
// energy to round-off; returns the simulation and its initial totals.
// The step's slowdown warnings (run/step_slowdown.hpp) go into `slowdowns` when given.
std::pair<Simulation, Totals> run_example_to_its_end(
    const char* deck, const std::vector<std::string>& overrides = {},
    std::vector<std::string>* slowdowns = nullptr) {
  const Problem problem =
      load_deck(std::filesystem::path(TESSERA_SOURCE_DIR) / "examples" / deck, overrides);
  const double end_time = problem.run.end_time;
  Simulation sim(problem.domain, problem.materials, problem.particles, problem.run);
  const Totals start = compute_totals(sim.particles());
  StepSlowdownWatch watch;
  while (sim.time() < end_time * (1.0 - 1e-12)) {
    sim.step(end_time - sim.time());
    if (const auto warning = watch.check(sim, problem.run); warning && slowdowns)
      slowdowns->push_back(*warning);
  }
  const Totals end = compute_totals(sim.particles());
  EXPECT_DOUBLE_EQ(sim.time(), end_time) << deck;
  EXPECT_EQ(end.mass, start.mass) << deck;
  EXPECT_NEAR(end.total_energy, start.total_energy, 1e-12 * start.total_energy) << deck;
  return {std::move(sim), start};
}

TEST(ExampleBlast, RunsToItsEndTimeConservingMassAndEnergy) {
  const auto [sim, start] = run_example_to_its_end("blast.toml");
  const Particles& p = sim.particles();
  double densest_heavy_gas = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.material[i] == 1) densest_heavy_gas = std::max(densest_heavy_gas, p.density[i]);
  EXPECT_GT(densest_heavy_gas, 6.0);
}

// At 100:1 the cells below the blast are crushed against the bottom wall near t = 0.042 s
// ("Particle motion" in docs/method.md): the step falls to 1 % of the run's largest, and the
// slowdown warning names a crushed air cell within its own size of the wall y_min.
TEST(ExampleBlast, AHundredToOneBlastRunsToItsEndTimeConservingMassAndEnergy) {
  std::vector<std::string> slowdowns;
  const auto [sim, start] =
      run_example_to_its_end("blast.toml", {"region[2].pressure=100.0"}, &slowdowns);
  const Particles& p = sim.particles();
  double densest_heavy_gas = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.material[i] == 1) densest_heavy_gas = std::max(densest_heavy_gas, p.density[i]);
  EXPECT_GT(densest_heavy_gas, 6.0);
  ASSERT_FALSE(slowdowns.empty()) << "the crushed cells' slowdown went unreported";
  EXPECT_LE(slowdowns.size(), 5u) << "one warning per slowdown, not per step";
  const std::string& first = slowdowns.front();
  EXPECT_NE(first.find("of the run's largest"), std::string::npos) << first;
  EXPECT_NE(first.find("(material 'air')"), std::string::npos) << first;
  EXPECT_NE(first.find("from the wall y_min"), std::string::npos) << first;
  EXPECT_NE(first.find("a crushed cell"), std::string::npos) << first;
}

// The `make demo` run (examples/demo.toml): a steel cylinder at 1.5 km/s into an aluminium
// plate reaches its end time with mass exact and total energy to round-off (the materials' own:
// the void carries none), the steel has pressed into the plate (its front 1 mm beyond the
// plate's initial face at x = 14.8 mm) and the plate's back face has bulged out 0.5 mm beyond
// its initial x = 22.8 mm.
TEST(ExampleDemo, TheImpactRunsToItsEndTimeConservingMassAndEnergy) {
  const auto [sim, start] = run_example_to_its_end("demo.toml");
  const Particles& p = sim.particles();
  double steel_front = 0.0, plate_back = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.is_void[i]) continue;
    if (p.material[i] == 0) steel_front = std::max(steel_front, p.x[i]);
    if (p.material[i] == 1 && std::abs(p.y[i]) < 0.002) plate_back = std::max(plate_back, p.x[i]);
  }
  std::printf("demo impact at %.0f us: steel front at x = %.2f mm, plate back at %.2f mm, "
              "plastic work %.4g J/m, %ld steps\n",
              1e6 * sim.time(), 1e3 * steel_front, 1e3 * plate_back, sim.plastic_work(), sim.step_count());
  EXPECT_GT(steel_front, 0.0158);
  EXPECT_GT(plate_back, 0.0233);
  EXPECT_GT(sim.plastic_work(), 0.1 * start.kinetic_energy);
}

}  // namespace
}  // namespace tessera
