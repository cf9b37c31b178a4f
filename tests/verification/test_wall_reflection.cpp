// Verification: gas striking a reflective wall, from Mach 1.3 to 130, and Noh's problem in a
// walled box. Both have exact solutions (Rankine-Hugoniot; Noh, J. Comput. Phys. 72, 1987), and
// both used to stop with a particle pushed through the wall (docs/method.md, "Particle
// motion").
//
// Wall reflection: an ideal gas (gamma = 1.4, rho1 = 1, p1 = 0.4, c1 = sqrt(0.56)) moving at
// -u0 into the wall x = 0. The reflected shock leaves the wall at speed
//   S = (gamma - 3)/4 u0 + sqrt(((gamma + 1)/4 u0)^2 + c1^2)
// with the gas at rest behind it: rho2 = rho1 (u0 + S)/S, p2 = p1 + rho1 (u0 + S) u0.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>

#include "tessera/core/domain.hpp"
#include "tessera/diagnostics/volume_error.hpp"
#include "tessera/riemann/exact_riemann.hpp"
#include "tessera/eos/ideal_gas.hpp"
#include "tessera/material/material.hpp"
#include "tessera/solver/simulation.hpp"

namespace tessera {
namespace {

constexpr double kSpacing = 0.0025;  // [m] the resolution
constexpr double kGamma = 1.4;

struct WallShock {
  double speed, density;
};

WallShock exact_wall_shock(double u0, double rho1, double p1) {
  const double c1 = std::sqrt(kGamma * p1 / rho1);
  const double a = 0.25 * (kGamma + 1.0) * u0;
  const double speed = 0.25 * (kGamma - 3.0) * u0 + std::sqrt(a * a + c1 * c1);
  return {speed, rho1 * (u0 + speed) / speed};
}

// The lattice the tube is filled with. A hexagonal lattice's rows run either along the tube
// (across the wall struck at x = 0) or across it (parallel to that wall): its rows are not
// mirrored by a wall either way (docs/method.md, "Particle motion").
enum class Lattice { square, hexagonal_rows_along_flow, hexagonal_rows_along_wall };

const char* lattice_name(Lattice lattice) {
  switch (lattice) {
    case Lattice::square: return "square";
    case Lattice::hexagonal_rows_along_flow: return "hexagonal_rows_along_flow";
    case Lattice::hexagonal_rows_along_wall: return "hexagonal_rows_along_wall";
  }
  return "";
}

// The tube's height: four lattice steps on the square lattice (the flow is 1-D); 20 steps on a
// hexagonal one (20 rows along the flow, so that both side walls are half a row from the
// lattice), whose wall cells are not alike along the wall.
double tube_height(Lattice lattice) {
  switch (lattice) {
    case Lattice::square: return 4 * kSpacing;
    case Lattice::hexagonal_rows_along_flow: return 20 * 0.5 * std::sqrt(3.0) * kSpacing;
    case Lattice::hexagonal_rows_along_wall: return 20 * kSpacing;
  }
  return 0.0;
}

// Gas of the given state moving at u along x on the lattice, filling the box [0, width] x
// [0, height]; points within a quarter step of the box's far sides are left out. The mass is
// set against the first mesh by the Simulation.
Particles tube_lattice(Lattice lattice, double width, double height, double density,
                       double pressure, double gamma, double u) {
  Particles p;
  const double e = pressure / ((gamma - 1.0) * density);
  const double row = 0.5 * std::sqrt(3.0) * kSpacing;
  const auto add = [&](double x, double y) {
    if (x < width - 0.25 * kSpacing && y < height)
      p.add(x, y, u, 0.0, density * kSpacing * kSpacing, density, e, 0, false);
  };
  if (lattice == Lattice::square) {
    const int nx = static_cast<int>(std::lround(width / kSpacing));
    const int ny = static_cast<int>(std::lround(height / kSpacing));
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) add((i + 0.5) * kSpacing, (j + 0.5) * kSpacing);
  } else if (lattice == Lattice::hexagonal_rows_along_flow) {
    for (int j = 0; (j + 0.5) * row < height; ++j)
      for (int i = 0; (i + 0.5) * kSpacing < width; ++i)
        add((i + 0.5 + 0.5 * (j % 2)) * kSpacing, (j + 0.5) * row);
  } else {
    for (int i = 0; (i + 0.5) * row < width; ++i)
      for (int j = 0; (j + 0.5) * kSpacing < height; ++j)
        add((i + 0.5) * row, (j + 0.5 + 0.5 * (i % 2)) * kSpacing);
  }
  return p;
}

// Square lattice filling [0, width] x [0, height] (Noh's problem).
Particles square_lattice(double width, double height, double density, double pressure,
                         double gamma, double u) {
  return tube_lattice(Lattice::square, width, height, density, pressure, gamma, u);
}

// Runs the gas into the wall x = 0 until the reflected shock has crossed 60 % of the tube, and
// checks that every particle stays inside and the density follows the exact solution.
void expect_exact_wall_reflection(double u0, Lattice lattice, bool periodic_sides = false) {
  const double rho1 = 1.0, p1 = 0.4;
  const double length = 0.25, height = tube_height(lattice);
  const WallShock exact = exact_wall_shock(u0, rho1, p1);
  const double end_time = 0.6 * length / exact.speed;  // the shock has crossed 60 % of the tube
  MaterialTable materials{fluid_material("gas", std::make_shared<IdealGas>(kGamma))};
  RunControl run;
  run.end_time = end_time;
  run.cfl = 0.3;
  // The gas keeps streaming in through the far wall (section 4.4's inflow aperture), so the
  // tube stays full instead of a rarefaction opening behind the gas.
  InflowSpec inflow;
  inflow.wall = Side::x_max;
  inflow.from = 0.0;
  inflow.to = height;
  inflow.speed = u0;
  inflow.spacing = kSpacing;
  inflow.is_void = false;
  inflow.density = rho1;
  inflow.internal_energy = p1 / ((kGamma - 1.0) * rho1);
  run.inflow.push_back(inflow);
  Domain tube{0.0, length, 0.0, height};
  if (periodic_sides) {
    tube.boundary[static_cast<int>(Side::y_min)] = BoundaryKind::periodic;
    tube.boundary[static_cast<int>(Side::y_max)] = BoundaryKind::periodic;
  }
  Simulation sim(tube, materials, tube_lattice(lattice, length, height, rho1, p1, kGamma, -u0),
                 run);
  while (sim.time() < end_time * (1.0 - 1e-12)) sim.step(end_time - sim.time());
  const Particles& q = sim.particles();
  // Density L1 over the tube, relative to the jump; every particle inside the box.
  double l1 = 0.0, volume = 0.0;
  for (std::size_t i = 0; i < q.size(); ++i) {
    ASSERT_GT(q.x[i], 0.0);
    ASSERT_LT(q.x[i], length);
    const double expected = q.x[i] < exact.speed * end_time ? exact.density : rho1;
    l1 += std::abs(q.density[i] - expected) * q.volume(i);
    volume += q.volume(i);
  }
  l1 /= volume * (exact.density - rho1);
  // The first cell is short of the exact density: wall heating, the known start-up error of
  // Lagrangian schemes at a wall (Noh 1987), which grows with the Mach number.
  double wall_density = 0.0;
  for (std::size_t i = 0; i < q.size(); ++i)
    if (q.x[i] < 0.5 * kSpacing) wall_density = std::max(wall_density, q.density[i]);
  ::testing::Test::RecordProperty("mach", std::to_string(u0 / std::sqrt(kGamma * p1 / rho1)));
  ::testing::Test::RecordProperty("density_l1_over_jump", std::to_string(l1));
  ::testing::Test::RecordProperty("wall_cell_density_over_exact",
                                  std::to_string(wall_density / exact.density));
  std::printf("wall reflection on the %s lattice, u0 = %g (Mach %.1f): %zu steps, L1(rho)/jump "
              "= %.4f, wall cell density %.3f of exact\n",
              lattice_name(lattice), u0, u0 / std::sqrt(kGamma * p1 / rho1),
              static_cast<std::size_t>(sim.step_count()), l1, wall_density / exact.density);
  EXPECT_LE(l1, u0 >= 100.0 ? 0.05 : 0.02);
}

class WallReflection : public ::testing::TestWithParam<double> {};

TEST_P(WallReflection, ReachesItsEndTimeWithTheExactReflectedShock) {
  expect_exact_wall_reflection(GetParam(), Lattice::square);
}

INSTANTIATE_TEST_SUITE_P(Mach1p3To130, WallReflection, ::testing::Values(1.5, 2.0, 5.0, 20.0, 100.0));

// Gas drawn away from a wall: the ideal gas above moving at +u0 away from the wall x = 0 in a
// closed tube 1 m long. The wall holds the gas at rest against it, so a rarefaction runs out
// from it: the exact flow is the Riemann problem (rho1, -u0, p1) | (rho1, u0, p1) about x = 0
// (its mirror image), u* = 0 (u0 = 1: p* = 0.0454, rho* = 0.211; u0 = 2: p* = 0.0019,
// rho* = 0.022). Compared over x < 0.4 m at t = 0.2 s, before the shock from the far wall
// (0.88 m from the near wall at u0 = 2) comes in. Generators by the wall follow
// their cells' centroids only where eq. (45) would carry them toward the wall faster; here
// the gas leaves the wall, and eq. (45) moves them (docs/method.md, "Particle motion").
struct DrawnAway {
  double u0;
  Lattice lattice;
};

class WallRarefaction : public ::testing::TestWithParam<DrawnAway> {};

TEST_P(WallRarefaction, GasDrawnAwayFromAWallFollowsTheExactFan) {
  const double rho1 = 1.0, p1 = 0.4, u0 = GetParam().u0, length = 1.0, end_time = 0.2;
  const double compared = 0.4;
  const Lattice lattice = GetParam().lattice;
  const double height = tube_height(lattice);
  const ExactRiemannProblem exact({rho1, -u0, p1}, {rho1, u0, p1}, kGamma);
  ASSERT_NEAR(exact.star_velocity(), 0.0, 1e-9);
  const double rho_star = exact.sample(0.0).density;
  MaterialTable materials{fluid_material("gas", std::make_shared<IdealGas>(kGamma))};
  RunControl run;
  run.end_time = end_time;
  run.cfl = 0.3;
  Simulation sim(Domain{0.0, length, 0.0, height}, materials,
                 tube_lattice(lattice, length, height, rho1, p1, kGamma, u0), run);
  while (sim.time() < end_time * (1.0 - 1e-12)) sim.step(end_time - sim.time());
  const Particles& q = sim.particles();
  double l1 = 0.0, volume = 0.0, largest_error = 0.0;
  const std::vector<double> errors = volume_errors(sim.mesh(), sim.coordinates(), q);
  for (std::size_t i = 0; i < q.size(); ++i) {
    ASSERT_GT(q.x[i], 0.0);
    ASSERT_LT(q.x[i], length);
    if (q.x[i] > compared) continue;
    l1 += std::abs(q.density[i] - exact.sample(q.x[i] / end_time).density) * q.volume(i);
    volume += q.volume(i);
    largest_error = std::max(largest_error, std::abs(errors[i]));
  }
  l1 /= volume * (rho1 - rho_star);
  std::printf("gas drawn away from a wall on the %s lattice, u0 = %g: %ld steps, L1(rho) / "
              "(rho1 - rho*) = %.4f, largest |V_ERR| within %.2f m = %.3f\n",
              lattice_name(lattice), u0, sim.step_count(), l1, compared, largest_error);
  EXPECT_LE(l1, 0.02);
  // The wall cells stretch as the gas leaves: their generators kept at their centroids keep
  // the geometry near m / rho (u0 = 1: 0.15 square, 0.43 hexagonal). Moved by eq. (45) where
  // it would not carry them toward the wall faster, they ran ahead of their cells: 0.69 and
  // 1.64. At u0 = 2 the gas at the wall is 45 times rarer than it was, and 1.4-1.6 remains.
  if (u0 == 1.0) {
    EXPECT_LE(largest_error, lattice == Lattice::square ? 0.3 : 0.6);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Speeds, WallRarefaction,
    ::testing::Values(DrawnAway{1.0, Lattice::square}, DrawnAway{2.0, Lattice::square},
                      DrawnAway{1.0, Lattice::hexagonal_rows_along_flow},
                      DrawnAway{2.0, Lattice::hexagonal_rows_along_flow}),
    [](const auto& info) {
      return std::string(lattice_name(info.param.lattice)) + "_u" +
             std::to_string(static_cast<int>(info.param.u0));
    });

// The hexagonal lattice with its rows along the flow, at Mach 27 and 130, between side walls
// (and at Mach 130 between periodic sides, where the lattice continues across them: no
// corners). It used to stop within the first 1-2 % of the run: a particle overtook the wall
// cell's and both were squeezed onto the wall until a face turned over (docs/method.md,
// "Particle motion"). Not covered, and known to be short of this: rows parallel to the struck
// wall, which the compression turns into a disordered glass (Mach 27 ends with the density L1
// at 10 % of the jump; Mach 130 stops at 80 % of its time).
struct HexagonalCase {
  double u0;
  Lattice lattice;
  bool periodic_sides;
};

class HexagonalWallReflection : public ::testing::TestWithParam<HexagonalCase> {};

TEST_P(HexagonalWallReflection, ReachesItsEndTimeWithTheExactReflectedShock) {
  expect_exact_wall_reflection(GetParam().u0, GetParam().lattice, GetParam().periodic_sides);
}

INSTANTIATE_TEST_SUITE_P(
    Mach27And130, HexagonalWallReflection,
    ::testing::Values(HexagonalCase{20.0, Lattice::hexagonal_rows_along_flow, false},
                      HexagonalCase{100.0, Lattice::hexagonal_rows_along_flow, false},
                      HexagonalCase{100.0, Lattice::hexagonal_rows_along_flow, true}),
    [](const auto& info) {
      return std::string(lattice_name(info.param.lattice)) +
             (info.param.periodic_sides ? "_periodic_sides" : "_walled") + "_u" +
             std::to_string(static_cast<int>(info.param.u0));
    });

// Noh's problem in the quarter plane: cold gas (gamma = 5/3) streaming radially inward at unit
// speed. The shock moves out at t/3; behind it rho = 16 and the gas is at rest; ahead of it the
// converging flow has rho = 1 + t/r. The axes are the mirror planes of the full problem; the
// outer walls hold the gas back, so the far corner is left out of the comparison.
TEST(Noh, CylindricalImplosionInAWalledBoxMatchesTheExactDensity) {
  const double gamma = 5.0 / 3.0, box = 0.3, end_time = 0.15;
  MaterialTable materials{fluid_material("gas", std::make_shared<IdealGas>(gamma))};
  Particles p = square_lattice(box, box, 1.0, 1e-6, gamma, 0.0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double r = std::hypot(p.x[i], p.y[i]);
    p.u[i] = -p.x[i] / r;
    p.v[i] = -p.y[i] / r;
  }
  RunControl run;
  run.end_time = end_time;
  run.cfl = 0.3;
  Simulation sim(Domain{0.0, box, 0.0, box}, materials, p, run);
  while (sim.time() < end_time * (1.0 - 1e-12)) sim.step(end_time - sim.time());
  const Particles& q = sim.particles();
  const double shock = end_time / 3.0, compared = 0.12;
  double l1 = 0.0, volume = 0.0;
  for (std::size_t i = 0; i < q.size(); ++i) {
    ASSERT_TRUE(q.x[i] > 0.0 && q.x[i] < box && q.y[i] > 0.0 && q.y[i] < box);
    const double r = std::hypot(q.x[i], q.y[i]);
    if (r > compared) continue;
    const double expected = r < shock ? 16.0 : 1.0 + end_time / r;
    l1 += std::abs(q.density[i] - expected) * q.volume(i);
    volume += q.volume(i);
  }
  l1 /= volume * 15.0;
  RecordProperty("density_l1_over_jump", std::to_string(l1));
  std::printf("Noh: %ld steps, L1(rho)/jump within r < %.2f = %.4f\n", sim.step_count(), compared,
              l1);
  EXPECT_LE(l1, 0.05);
}

}  // namespace
}  // namespace tessera
