// Verification: spall ([material.failure]; docs/method.md, "Spall") in the plate impact of
// examples/spall_plate.toml: a 1 mm aluminium flyer at 400 m/s on a 2 mm aluminium target, in
// uniaxial strain. The releases from the flyer's back and from the target's rear face meet about
// 1 mm inside the rear face; with a spall strength well below the tension they make there, the
// target parts at that plane and its rear face's velocity is pulled back by
// 2 sigma_spall / (rho0 c0) (the acoustic estimate of the pullback); with a spall strength above
// the tension it stays whole and the rear face slows almost to rest.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "tessera/diagnostics/totals.hpp"
#include "tessera/solver/boundary_flow.hpp"
#include "tessera/setup/deck.hpp"
#include "tessera/solver/simulation.hpp"

namespace tessera {
namespace {

const std::filesystem::path kSpallDeck =
    std::filesystem::path(TESSERA_SOURCE_DIR) / "examples" / "spall_plate.toml";

constexpr double kRearFace = 0.0045;  // m, the target's rear face at t = 0
constexpr double kSpacing = 0.00005;  // m, the deck's lattice spacing
constexpr double kRho0 = 2785.0, kC0 = 5328.0;  // aluminium, Table I

struct SpallRun {
  std::vector<double> first_failed_depths;  // initial distance from the rear face [m]
  long failed = 0;                          // particles failed at the end
  double rear_peak = 0.0, rear_minimum_after_peak = 0.0;  // rear face's velocity [m/s]
  Totals start, end;  // with what the walls took (their impulse), as solver/boundary_flow.hpp

  long void_added = 0;
};

SpallRun run_spall(double spall_strength, std::vector<std::string> overrides = {}) {
  overrides.push_back("run.end_time=1.2e-6");
  overrides.push_back("material[1].failure.spall_strength=" + std::to_string(spall_strength));
  const Problem problem = load_deck(kSpallDeck, overrides);
  Simulation sim(problem.domain, problem.materials, problem.particles, problem.run);
  SpallRun run;
  run.start = compute_totals(sim.particles());
  // Every particle's initial position, by id; the rear face: the target's last particle in a row.
  std::map<long, double> initial_x;
  long rear_id = -1;
  double rear_x = 0.0;
  const Particles& p = sim.particles();
  for (std::size_t i = 0; i < p.size(); ++i) {
    initial_x[p.id[i]] = p.x[i];
    if (!p.is_void[i] && p.material[i] == 1 && p.y[i] < kSpacing && p.x[i] > rear_x) {
      rear_x = p.x[i];
      rear_id = p.id[i];
    }
  }
  bool peaked = false;
  while (sim.time() < problem.run.end_time * (1.0 - 1e-12)) {
    sim.step(problem.run.end_time - sim.time());
    const Particles& q = sim.particles();
    long failed = 0;
    for (std::size_t i = 0; i < q.size(); ++i) {
      failed += q.failed[i];
      if (q.id[i] != rear_id) continue;
      // The peak: the first plateau at about 2 u_p = 400 m/s; the minimum after it.
      if (q.u[i] > run.rear_peak) {
        run.rear_peak = q.u[i];
        run.rear_minimum_after_peak = q.u[i];
      }
      peaked = peaked || q.u[i] > 350.0;
      if (peaked) run.rear_minimum_after_peak = std::min(run.rear_minimum_after_peak, q.u[i]);
    }
    if (run.failed == 0 && failed > 0)
      for (std::size_t i = 0; i < q.size(); ++i)
        if (q.failed[i]) run.first_failed_depths.push_back(kRearFace - initial_x[q.id[i]]);
    run.failed = failed;
  }
  run.end = compute_totals(sim.particles());
  // The channel's walls push on the fragments across them: their impulse closes the balance.
  run.end.momentum_x += sim.boundary_flow().total_momentum_x();
  run.end.momentum_y += sim.boundary_flow().total_momentum_y();
  run.end.total_energy += sim.boundary_flow().total_energy();
  run.void_added = sim.void_added();
  return run;
}

void expect_conserved(const SpallRun& run) {
  const double momentum_scale = run.start.kinetic_energy / 400.0;
  EXPECT_NEAR(run.end.total_energy, run.start.total_energy, 1e-12 * run.start.total_energy);
  EXPECT_NEAR(run.end.momentum_x, run.start.momentum_x, 1e-12 * momentum_scale);
  EXPECT_NEAR(run.end.momentum_y, run.start.momentum_y, 1e-12 * momentum_scale);
  EXPECT_NEAR(run.end.mass, run.start.mass, 1e-14 * run.start.mass);
}

TEST(Spall, TheTargetPartsWhereTheReleasesMeetAndItsRearFaceShowsThePullback) {
  constexpr double kSpallStrength = 1.0e9;  // Pa, a third of the 3.1 GPa of the impact
  const SpallRun run = run_spall(kSpallStrength);
  ASSERT_FALSE(run.first_failed_depths.empty());
  double mean_depth = 0.0;
  for (double d : run.first_failed_depths) mean_depth += d;
  mean_depth /= static_cast<double>(run.first_failed_depths.size());
  const double pullback = run.rear_peak - run.rear_minimum_after_peak;
  const double acoustic_pullback = 2.0 * kSpallStrength / (kRho0 * kC0);
  std::printf("spall at 1 GPa: first failure %.3f mm from the rear face (%zu particles; the "
              "releases meet 1 mm inside it, 0.924 mm with the elastic release's speed); %ld "
              "failed by 1.2 us, %ld void particles added; rear face %.1f m/s, pulled back by "
              "%.1f m/s (2 sigma / (rho0 c0) = %.1f m/s); energy change %.2e\n",
              1e3 * mean_depth, run.first_failed_depths.size(), run.failed, run.void_added,
              run.rear_peak, pullback, acoustic_pullback,
              (run.end.total_energy - run.start.total_energy) / run.start.total_energy);
  // The target parts at the plane where the releases meet, within two cells.
  for (double d : run.first_failed_depths) EXPECT_NEAR(d, 0.001, 2.0 * kSpacing);
  EXPECT_GT(run.void_added, 0);  // void has moved into the crack
  // The free surface reaches 2 u_p (less the elastic precursor's share) and is pulled back.
  EXPECT_NEAR(run.rear_peak, 400.0, 20.0);
  EXPECT_NEAR(pullback, acoustic_pullback, 0.15 * acoustic_pullback);
  expect_conserved(run);
}

TEST(Spall, ASpallStrengthAboveTheTensionLeavesTheTargetWhole) {
  const SpallRun run = run_spall(2.0e10);
  std::printf("spall at 20 GPa: %ld failed; rear face %.1f m/s, then down to %.1f m/s\n",
              run.failed, run.rear_peak, run.rear_minimum_after_peak);
  EXPECT_EQ(run.failed, 0);
  // Nothing parts: the release from the flyer's back reaches the rear face and brings it
  // almost to rest.
  EXPECT_LT(run.rear_minimum_after_peak, 0.15 * run.rear_peak);
  expect_conserved(run);
}

// [void] open_cracks = false: the cracks stay as stretched cells. A flyer at 2 km/s then runs
// through its spall, conserving energy.
TEST(Spall, WithoutCrackVoidAFastImpactSpallsAndConserves) {
  const SpallRun run = run_spall(1.0e9, {"region[1].velocity=[2000.0, 0.0]", "void.open_cracks=false"});
  std::printf("spall at 2 km/s without crack void: %ld failed, energy change %.2e\n", run.failed,
              (run.end.total_energy - run.start.total_energy) / run.start.total_energy);
  EXPECT_GT(run.failed, 0);
  expect_conserved(run);
}

// With void moving into the cracks (the default), the 2 km/s fragment field used to stop the run
// at 0.74 us: cells beside a crack left with coupled neighbours nearly on one line got stress
// gradients worth TPa of traction (docs/method.md, "Spall"; numerics/least_squares_gradient).
// It must run through, with void in its cracks, conserving energy.
TEST(Spall, WithCrackVoidAFastImpactRunsThroughItsFragmentsAndConserves) {
  const SpallRun run = run_spall(1.0e9, {"region[1].velocity=[2000.0, 0.0]"});
  std::printf("spall at 2 km/s with crack void: %ld failed, %ld void particles added, energy "
              "change %.2e\n",
              run.failed, run.void_added,
              (run.end.total_energy - run.start.total_energy) / run.start.total_energy);
  EXPECT_GT(run.failed, 0);
  EXPECT_GT(run.void_added, 0);
  expect_conserved(run);
}

}  // namespace
}  // namespace tessera
