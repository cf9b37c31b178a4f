// Verification: a strong planar shock stays planar. Toro's test 3 (Riemann Solvers and Numerical
// Methods for Fluid Dynamics, table 4.1): ideal gas, gamma = 1.4, (rho, u, p) = (1, 0, 1000) |
// (1, 0, 0.01) at x = 0.5, t = 0.012 s, in the channel [0, 1] x [0, 0.05] with reflective walls,
// lattice spacing 0.0025 (8,000 particles square, 9,178 hexagonal), MUSCL, CFL 0.3; and on the
// hexagonal lattice between periodic sides (24 rows, 0.0520 m high, 9,576 particles).
// Exact: p* = 460.894, u* = 19.5975, shocked density 5.99924, shock speed 23.5160.
//
// The flow is one-dimensional, so the transverse velocity v and the scatter of the shocked
// density measure how well the scheme keeps a strong shock planar. A shared Barth-Jespersen
// factor for u and v, and the own-half clip of the normal velocity, let an odd-even row
// perturbation grow at the front (|v| 5 % of u*, density scatter 6 % on the square lattice;
// docs/method.md, "Reconstruction and limiting").
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "tessera/riemann/exact_riemann.hpp"
#include "tessera/setup/deck.hpp"
#include "tessera/solver/simulation.hpp"

namespace tessera {
namespace {

constexpr double kEndTime = 0.012;     // [s]
constexpr double kDiaphragm = 0.5;     // [m]
constexpr double kHeight = 0.05;       // channel height [m]
constexpr double kSpacing = 0.0025;    // lattice spacing [m]
constexpr double kShockSpeed = 23.5160;  // [m/s], Rankine-Hugoniot with the exact p*

const ExactRiemannProblem& exact_toro3() {
  static const ExactRiemannProblem exact({1.0, 0.0, 1000.0}, {1.0, 0.0, 0.01}, 1.4);
  return exact;
}

// The channel's height: kHeight between walls; between periodic sides, 24 rows of the
// hexagonal lattice (0.0520 m), so that the lattice continues across the seam.
double channel_height(const std::string& lattice, bool periodic) {
  return periodic && lattice == "hexagonal" ? 24.0 * 0.5 * std::sqrt(3.0) * kSpacing : kHeight;
}

// Toro 3 from examples/sod.toml with the states, time, CFL and lattice replaced; with
// `periodic`, the channel's sides y_min, y_max are a periodic pair instead of walls.
Particles run_toro3(const std::string& lattice, bool periodic) {
  const double height = channel_height(lattice, periodic);
  std::vector<std::string> overrides = {
      fmt::format("run.end_time={}", kEndTime), "run.cfl=0.3", "run.reconstruction=\"muscl\"",
      fmt::format("domain.y_max={}", height), "region[0].pressure=1000.0",
      "region[1].density=1.0", "region[1].pressure=0.01"};
  if (periodic) {
    overrides.push_back("domain.boundaries.y_min=\"periodic\"");
    overrides.push_back("domain.boundaries.y_max=\"periodic\"");
  }
  for (int r = 0; r < 2; ++r) {
    overrides.push_back(fmt::format("region[{}].y_max={}", r, height));
    overrides.push_back(fmt::format("region[{}].spacing={}", r, kSpacing));
    overrides.push_back(fmt::format("region[{}].lattice=\"{}\"", r, lattice));
  }
  const Problem problem =
      load_deck(std::filesystem::path(TESSERA_SOURCE_DIR) / "examples" / "sod.toml", overrides);
  EXPECT_DOUBLE_EQ(problem.run.end_time, kEndTime);
  Simulation sim(problem.domain, problem.materials, problem.particles, problem.run);
  while (sim.time() < kEndTime * (1.0 - 1e-12)) sim.step(kEndTime - sim.time());
  return sim.particles();
}

struct Channel {
  std::string lattice;
  bool periodic;  // sides y_min, y_max a periodic pair (else walls)
  std::string name() const { return lattice + (periodic ? "_periodic" : "_walls"); }
};

void PrintTo(const Channel& channel, std::ostream* os) { *os << channel.name(); }

class StrongShock : public ::testing::TestWithParam<Channel> {};

TEST_P(StrongShock, StaysPlanarOnTheLattice) {
  const ExactRiemannProblem& exact = exact_toro3();
  const double u_star = exact.star_velocity();
  ASSERT_NEAR(u_star, 19.5975, 1e-3);
  ASSERT_NEAR(exact.star_pressure(), 460.894, 1e-2);
  const double rho_shocked = exact.sample(0.5 * (u_star + kShockSpeed)).density;
  ASSERT_NEAR(rho_shocked, 5.99924, 1e-4);
  const double rho_lowest = exact.sample(0.5 * u_star).density;  // the rarefied gas, 0.57506

  const Channel& channel = GetParam();
  const bool square = channel.lattice == "square";
  const double height = channel_height(channel.lattice, channel.periodic);
  const Particles p = run_toro3(channel.lattice, channel.periodic);
  // The shocked slab between the contact and the shock, away from both.
  const double slab_begin = kDiaphragm + u_star * kEndTime + 0.005;
  const double slab_end = kDiaphragm + kShockSpeed * kEndTime - 0.01;
  double fastest_v = 0.0, fastest_v_slab = 0.0, l1 = 0.0;
  double n = 0.0, sum = 0.0, sum_sq = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    fastest_v = std::max(fastest_v, std::abs(p.v[i]));
    const double rho_exact = exact.sample((p.x[i] - kDiaphragm) / kEndTime).density;
    l1 += std::abs(p.density[i] - rho_exact) * p.volume(i);
    if (p.x[i] > slab_begin && p.x[i] < slab_end) {
      fastest_v_slab = std::max(fastest_v_slab, std::abs(p.v[i]));
      n += 1.0;
      sum += p.density[i];
      sum_sq += p.density[i] * p.density[i];
    }
  }
  const double mean = sum / n;
  const double scatter = std::sqrt(std::max(0.0, sum_sq / n - mean * mean)) / mean;
  // Mean |rho - rho_exact| over the tube, as a fraction of the density range of the solution.
  const double l1_fraction = l1 / (1.0 * height) / (rho_shocked - rho_lowest);
  std::printf("Toro 3 %s: %zu particles, max |v| / u* = %.3g (shocked slab %.3g), slab: %.0f "
              "particles, mean rho %.5f (exact %.5f), scatter %.3f%%, L1(rho) %.3f%% of the "
              "range\n",
              channel.name().c_str(), p.size(), fastest_v / u_star, fastest_v_slab / u_star, n, mean,
              rho_shocked, 100.0 * scatter, 100.0 * l1_fraction);
  ASSERT_GT(n, 1000.0);
  EXPECT_NEAR(mean, rho_shocked, 0.01 * rho_shocked);
  // The aim: a scatter below 1 %, |v| below 1e-3 u* in the slab. The square lattice reaches
  // 0.074 %, the hexagonal one between periodic sides 0.25 %; between walls the hexagonal
  // lattice 0.51 % and 8.7e-4 u*: its wall rows (below) disturb the slab. With the generators
  // near the side walls following their centroids across the channel whatever the flow's
  // direction it was 1.12 % and 1.07e-3 u* (docs/method.md, "Particle motion").
  const bool hexagonal_walls = !square && !channel.periodic;
  EXPECT_LT(scatter, 0.01);
  EXPECT_LT(l1_fraction, 0.02);
  EXPECT_LT(fastest_v_slab, 1e-3 * u_star);
  // Anywhere: on the square lattice the flow is 1-D up to round-off (observed 5e-11 u*), and so
  // on the hexagonal lattice between periodic sides (2e-14 u*): the scheme keeps the shock
  // planar on either lattice, and what remains is the walls'. Between walls the hexagonal lattice
  // cannot continue through a wall (a row and its mirror image are not staggered), so the wall
  // rows' cells differ from the others and the front sets them moving across the channel as it
  // passes, at first order too: 2.5 % of u* observed at the front in the two rows next to each
  // wall, 0.3 % in the other rows.
  EXPECT_LT(fastest_v, (hexagonal_walls ? 3e-2 : 1e-3) * u_star);
}

INSTANTIATE_TEST_SUITE_P(Lattices, StrongShock,
                         ::testing::Values(Channel{"square", false}, Channel{"hexagonal", false},
                                           Channel{"hexagonal", true}),
                         [](const auto& info) { return info.param.name(); });

}  // namespace
}  // namespace tessera
