// Dukowicz two-shock solver (docs/method.md, "Riemann solver") against (i) bisection of its own two
// wave curves, written here independently of the closed form, (ii) the exact ideal-gas solver,
// (iii) an exact single shock of a linear U_s = c0 + S u_p Hugoniot, (iv) mirror symmetry.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "tessera/core/error.hpp"
#include "tessera/riemann/dukowicz.hpp"
#include "tessera/riemann/exact_riemann.hpp"
#include "tessera/riemann/riemann_solver.hpp"

namespace tessera {
namespace {

RiemannSide ideal_gas_side(double density, double velocity, double pressure, double gamma) {
  return {density, pressure, velocity, std::sqrt(gamma * pressure / density), 0.5 * (gamma + 1.0)};
}

RiemannSide mirrored(const RiemannSide& s) {
  RiemannSide m = s;
  m.normal_velocity = -s.normal_velocity;
  return m;
}

// --- The two wave curves, written from the wave relation p - p_k = rho_k (a_k + A_k v) v with
// v = |w - u_k| on the compressive side. Beyond the vertex, where dp/dw = 0, the parabola is
// replaced by its point reflection about the vertex so the curve stays monotone.
double compressive_left(const RiemannSide& s, double w) {
  const double v = s.normal_velocity - w;
  return s.pressure + s.density * (s.sound_speed + s.hugoniot_slope * v) * v;
}
double compressive_right(const RiemannSide& s, double w) {
  const double v = w - s.normal_velocity;
  return s.pressure + s.density * (s.sound_speed + s.hugoniot_slope * v) * v;
}
// dp/dw = 0: -rho (a + 2 A v) = 0, v = -a / (2A).
double left_vertex(const RiemannSide& s) {
  return s.normal_velocity + s.sound_speed / (2.0 * s.hugoniot_slope);
}
double right_vertex(const RiemannSide& s) {
  return s.normal_velocity - s.sound_speed / (2.0 * s.hugoniot_slope);
}
double left_curve(const RiemannSide& s, double w) {
  const double wv = left_vertex(s);
  if (w <= wv) return compressive_left(s, w);
  return 2.0 * compressive_left(s, wv) - compressive_left(s, 2.0 * wv - w);
}
double right_curve(const RiemannSide& s, double w) {
  const double wv = right_vertex(s);
  if (w >= wv) return compressive_right(s, w);
  return 2.0 * compressive_right(s, wv) - compressive_right(s, 2.0 * wv - w);
}

// Root of left_curve - right_curve (decreasing in w) by bracketing and bisection.
RiemannSolution bisect_curves(const RiemannSide& l, const RiemannSide& r) {
  auto gap = [&](double w) { return left_curve(l, w) - right_curve(r, w); };
  const double scale = l.sound_speed + r.sound_speed + 1e-30;
  double lo = std::min(l.normal_velocity, r.normal_velocity) - scale;
  double hi = std::max(l.normal_velocity, r.normal_velocity) + scale;
  while (gap(lo) < 0.0) lo -= 2.0 * (hi - lo);
  while (gap(hi) > 0.0) hi += 2.0 * (hi - lo);
  for (int i = 0; i < 2000; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (mid == lo || mid == hi) break;
    (gap(mid) > 0.0 ? lo : hi) = mid;
  }
  const double w = 0.5 * (lo + hi);
  return {w, 0.5 * (left_curve(l, w) + right_curve(r, w))};
}

// Branch by the d / dP conditions of docs/method.md, "Riemann solver".
char classify(const RiemannSide& l, const RiemannSide& r) {
  const double BL = l.density * l.hugoniot_slope, BR = r.density * r.hugoniot_slope;
  const double d = left_vertex(l) - right_vertex(r);
  const double dP = compressive_left(l, left_vertex(l)) - compressive_right(r, right_vertex(r));
  if (d >= 0.0) {
    if (-dP - BL * d * d > 0.0) return 'D';
    if (BR * d * d - dP < 0.0) return 'C';
    return 'A';
  }
  if (-dP - BR * d * d > 0.0) return 'D';
  if (BL * d * d - dP < 0.0) return 'C';
  return 'B';
}

// Branch by where the root lies: A neither curve reflected, B both, C the left, D the right.
char branch_of_root(const RiemannSide& l, const RiemannSide& r, double w) {
  const bool left_reflected = w > left_vertex(l), right_reflected = w < right_vertex(r);
  if (left_reflected && right_reflected) return 'B';
  if (left_reflected) return 'C';
  if (right_reflected) return 'D';
  return 'A';
}

void expect_matches_bisection(const RiemannSide& l, const RiemannSide& r) {
  const RiemannSolution closed = DukowiczSolver().solve(l, r);
  const RiemannSolution root = bisect_curves(l, r);
  const double u_scale = std::abs(l.normal_velocity) + std::abs(r.normal_velocity) +
                         l.sound_speed + r.sound_speed;
  const double p_scale = std::abs(l.pressure) + std::abs(r.pressure) +
                         l.density * l.sound_speed * l.sound_speed +
                         r.density * r.sound_speed * r.sound_speed +
                         std::abs(root.pressure);
  EXPECT_NEAR(closed.velocity, root.velocity, 1e-12 * u_scale);
  EXPECT_NEAR(closed.pressure, root.pressure, 1e-12 * p_scale);
}

constexpr double kGamma = 1.4;

// Metals, SI: density, bulk sound speed c0, Hugoniot slope S (the paper's Table I).
struct Metal {
  double density, c0, slope;
};
constexpr Metal kAluminium{2785.0, 5328.0, 1.338};
constexpr Metal kSteel{7896.0, 4569.0, 1.490};
constexpr Metal kBeryllium{1850.0, 7998.0, 1.124};

RiemannSide metal_side(const Metal& m, double velocity, double pressure) {
  return {m.density, pressure, velocity, m.c0, m.slope};
}

// --- (i) closed form == bisection of the curves, each branch exercised.

TEST(DukowiczSolver, EachBranchMatchesBisectionOfItsCurves) {
  struct Case {
    RiemannSide left, right;
    char branch;
  };
  const std::vector<Case> cases = {
      // Toro's table 4.1, gases with A = (gamma+1)/2
      {ideal_gas_side(1.0, 0.0, 1.0, kGamma), ideal_gas_side(0.125, 0.0, 0.1, kGamma), 'C'},
      {ideal_gas_side(1.0, -2.0, 0.4, kGamma), ideal_gas_side(1.0, 2.0, 0.4, kGamma), 'B'},
      {ideal_gas_side(1.0, 0.0, 0.01, kGamma), ideal_gas_side(1.0, 0.0, 100.0, kGamma), 'D'},
      {ideal_gas_side(5.99924, 19.5975, 460.894, kGamma),
       ideal_gas_side(5.99242, -6.19633, 46.0950, kGamma), 'A'},
      // unlike metals, B_L != B_R in every branch
      {metal_side(kSteel, 100.0, 1e9), metal_side(kAluminium, -50.0, 1e5), 'A'},
      {metal_side(kAluminium, -3000.0, 1e5), metal_side(kSteel, 3000.0, 1e5), 'B'},
      {metal_side(kSteel, 0.0, 3e10), metal_side(kBeryllium, 2000.0, 1e5), 'C'},
      {metal_side(kBeryllium, -2000.0, 1e5), metal_side(kSteel, 0.0, 3e10), 'D'},
  };
  std::set<char> hit;
  for (const Case& c : cases) {
    SCOPED_TRACE(std::string("branch ") + c.branch);
    ASSERT_EQ(classify(c.left, c.right), c.branch);
    ASSERT_EQ(branch_of_root(c.left, c.right, bisect_curves(c.left, c.right).velocity), c.branch);
    expect_matches_bisection(c.left, c.right);
    hit.insert(c.branch);
  }
  EXPECT_EQ(hit, (std::set<char>{'A', 'B', 'C', 'D'}));
}

TEST(DukowiczSolver, RandomStatesMatchBisectionInAllBranches) {
  std::mt19937_64 rng(20240611);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto log_uniform = [&](double lo, double hi) { return lo * std::pow(hi / lo, unit(rng)); };
  std::set<char> hit;
  for (int i = 0; i < 4000; ++i) {
    RiemannSide l{log_uniform(0.1, 10.0), log_uniform(0.01, 100.0), 6.0 * (unit(rng) - 0.5),
                  log_uniform(0.3, 3.0), 1.0 + unit(rng)};
    RiemannSide r{log_uniform(0.1, 10.0), log_uniform(0.01, 100.0), 6.0 * (unit(rng) - 0.5),
                  log_uniform(0.3, 3.0), 1.0 + unit(rng)};
    const char branch = classify(l, r);
    ASSERT_EQ(branch_of_root(l, r, bisect_curves(l, r).velocity), branch) << "case " << i;
    expect_matches_bisection(l, r);
    hit.insert(branch);
  }
  EXPECT_EQ(hit, (std::set<char>{'A', 'B', 'C', 'D'}));
}

// --- (ii) against the exact ideal-gas solution.

TEST(DukowiczSolver, ShockTubesAgainstExactIdealGasWithinTwoShockError) {
  // Tolerances are the two-shock approximation error, not round-off: the quadratic uses the
  // strong-shock slope A = (gamma+1)/2 where a weak gas wave has (gamma+1)/4, and it continues
  // the parabola for expansions. Each bound sits just above the error this solver makes
  // (docs/method.md, "Riemann solver": Sod p* = 0.387 against 0.303), so a change in the physics
  // shows.
  struct Case {
    const char* name;
    double rl, ul, pl, rr, ur, pr;
    double p_rel_tol;  // |p*_D - p*_exact| / p*_exact
    double u_tol;      // |u*_D - u*_exact|, in units of the data's velocities
  };
  const std::vector<Case> cases = {
      {"Sod (Toro 1): error 28% in p*, 0.083 in u*", 1, 0, 1, 0.125, 0, 0.1, 0.29, 0.09},
      {"Toro 3, strong shock: 39%, 3.5", 1, 0, 1000, 1, 0, 0.01, 0.40, 3.6},
      {"Toro 4, strong shock to the left: 39%, 1.1", 1, 0, 0.01, 1, 0, 100, 0.40, 1.1},
      {"Toro 5, two shocks: 16%, 0.14", 5.99924, 19.5975, 460.894, 5.99242, -6.19633, 46.0950,
       0.17, 0.15},
      {"two weak shocks (collision at Mach 0.085): 0.52%", 1, 0.1, 1, 1, -0.1, 1, 0.006, 1e-15},
      {"two rarefactions (Mach 0.42): 31%", 1, -0.5, 1, 1, 0.5, 1, 0.32, 1e-15},
      {"1% pressure jump: 1.1e-5", 1, 0, 1.01, 1, 0, 1, 1.1e-5, 2e-8},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const ExactRiemannProblem exact({c.rl, c.ul, c.pl}, {c.rr, c.ur, c.pr}, kGamma);
    const RiemannSolution approx = DukowiczSolver().solve(ideal_gas_side(c.rl, c.ul, c.pl, kGamma),
                                                          ideal_gas_side(c.rr, c.ur, c.pr, kGamma));
    EXPECT_NEAR(approx.pressure, exact.star_pressure(), c.p_rel_tol * exact.star_pressure());
    EXPECT_NEAR(approx.velocity, exact.star_velocity(), c.u_tol);
  }
}

TEST(DukowiczSolver, ToroTest2DoubleRarefactionNeedsTheCallersTensionClamp) {
  // 123 problem: the continued parabolas cross far below zero (p* = -3.14); clamped at the gas's
  // tension limit 0 it is within the exact p* = 0.00189 of the truth, u* = 0 by symmetry.
  const ExactRiemannProblem exact({1, -2, 0.4}, {1, 2, 0.4}, kGamma);
  const RiemannSolution approx = DukowiczSolver().solve(ideal_gas_side(1, -2, 0.4, kGamma),
                                                        ideal_gas_side(1, 2, 0.4, kGamma));
  EXPECT_LT(approx.pressure, 0.0);
  EXPECT_NEAR(std::max(0.0, approx.pressure), exact.star_pressure(), 0.0019);
  EXPECT_EQ(approx.velocity, 0.0);
}

// The error of the two-shock approximation is second order in the wave amplitude eps: the
// quadratic agrees with the exact shock and isentrope to first order (acoustic impedance
// rho a) and differs at second order (slope (gamma+1)/2 instead of (gamma+1)/4). Measured
// error / eps^2: 0.094-0.107 for a pressure jump eps, 0.58-0.62 for u = +-eps.
void expect_second_order_in_amplitude(double (*pressure_jump)(double),
                                      double (*velocity_jump)(double), double coefficient) {
  double previous_error = 0.0;
  for (double eps : {1e-1, 1e-2, 1e-3, 1e-4}) {
    SCOPED_TRACE(eps);
    const double pl = 1.0 + pressure_jump(eps), ul = velocity_jump(eps);
    const ExactRiemannProblem exact({1.0, ul, pl}, {1.0, -ul, 1.0}, kGamma);
    const RiemannSolution approx = DukowiczSolver().solve(ideal_gas_side(1.0, ul, pl, kGamma),
                                                          ideal_gas_side(1.0, -ul, 1.0, kGamma));
    const double error = std::abs(approx.pressure - exact.star_pressure());
    EXPECT_LT(error, coefficient * eps * eps);
    if (previous_error > 0.0) {
      EXPECT_GT(previous_error / error, 90.0);  // 100 for second order, 10 for first
    }
    previous_error = error;
  }
}

TEST(DukowiczSolver, ErrorAgainstExactVanishesQuadraticallyWithPressureJump) {
  expect_second_order_in_amplitude([](double eps) { return eps; }, [](double) { return 0.0; },
                                   0.11);
}

TEST(DukowiczSolver, ErrorAgainstExactVanishesQuadraticallyForCollisionAndExpansion) {
  expect_second_order_in_amplitude([](double) { return 0.0; }, [](double eps) { return eps; },
                                   0.62);
  expect_second_order_in_amplitude([](double) { return 0.0; }, [](double eps) { return -eps; },
                                   0.62);
}

// --- (iii) exact on a pure shock of a linear Hugoniot U_s = c0 + S u_p.

TEST(DukowiczSolver, SymmetricImpactIsTheExactLinearHugoniotShock) {
  // Two identical blocks colliding at +-u_p: u* = 0 and each side carries the shock
  // p* - p0 = rho0 (c0 + S u_p) u_p, which the quadratic with a = c0, A = S reproduces.
  const double p0 = 1e5;
  for (const Metal& m : {kAluminium, kSteel, kBeryllium}) {
    for (double up : {10.0, 500.0, 3000.0}) {
      const RiemannSolution s =
          DukowiczSolver().solve(metal_side(m, up, p0), metal_side(m, -up, p0));
      const double p_hugoniot = p0 + m.density * (m.c0 + m.slope * up) * up;
      EXPECT_NEAR(s.pressure, p_hugoniot, 1e-12 * p_hugoniot);
      EXPECT_NEAR(s.velocity, 0.0, 1e-12 * m.c0);
    }
  }
}

TEST(DukowiczSolver, ShockedStateAgainstRestStateIsTheExactSingleShock) {
  // Right: material at rest at p0. Left: the state behind a right-facing shock of particle
  // speed u_p (Rankine-Hugoniot: rho1 = rho0 U_s/(U_s - u_p), p1 = p0 + rho0 U_s u_p). The
  // right curve passes through (u_p, p1) and the left curve through its own state, whatever its
  // sound speed and slope, so the answer is (u_p, p1) exactly.
  const double p0 = 1e5;
  for (const Metal& m : {kAluminium, kSteel, kBeryllium}) {
    for (double up : {10.0, 500.0, 3000.0}) {
      const double shock_speed = m.c0 + m.slope * up;
      const double p1 = p0 + m.density * shock_speed * up;
      const RiemannSide shocked{m.density * shock_speed / (shock_speed - up), p1, up,
                                1.3 * shock_speed, 1.2 * m.slope};
      const RiemannSolution s = DukowiczSolver().solve(shocked, metal_side(m, 0.0, p0));
      EXPECT_NEAR(s.velocity, up, 1e-12 * shock_speed);
      EXPECT_NEAR(s.pressure, p1, 1e-12 * p1);
    }
  }
}

// --- (iv) symmetry and degenerate data.

TEST(DukowiczSolver, MirroredStatesGiveZeroContactVelocity) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int i = 0; i < 1000; ++i) {
    const double a = 100.0 + 5000.0 * unit(rng);
    // |u| up to 10 a: strong compressions and expansions, every branch of A and B
    const RiemannSide left{1.0 + 9000.0 * unit(rng), 1e9 * (unit(rng) - 0.2),
                           20.0 * a * (unit(rng) - 0.5), a, 1.0 + unit(rng)};
    const RiemannSolution s = DukowiczSolver().solve(left, mirrored(left));
    EXPECT_LE(std::abs(s.velocity), 1e-14 * a) << "case " << i;
  }
}

TEST(DukowiczSolver, SwappingSidesReversesTheContactVelocity) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int i = 0; i < 1000; ++i) {
    const RiemannSide l{0.1 + 10.0 * unit(rng), 10.0 * unit(rng), 4.0 * (unit(rng) - 0.5),
                        0.2 + unit(rng), 1.0 + unit(rng)};
    const RiemannSide r{0.1 + 10.0 * unit(rng), 10.0 * unit(rng), 4.0 * (unit(rng) - 0.5),
                        0.2 + unit(rng), 1.0 + unit(rng)};
    const RiemannSolution forward = DukowiczSolver().solve(l, r);
    const RiemannSolution backward = DukowiczSolver().solve(mirrored(r), mirrored(l));
    EXPECT_NEAR(backward.velocity, -forward.velocity, 1e-14 * (l.sound_speed + r.sound_speed));
    EXPECT_NEAR(backward.pressure, forward.pressure, 1e-14 * (1.0 + std::abs(forward.pressure)));
  }
}

TEST(DukowiczSolver, EqualStatesAreReturnedExactly) {
  const RiemannSide s{7896.0, 2.5e9, 123.4, 4569.0, 1.49};
  const RiemannSolution r = DukowiczSolver().solve(s, s);
  EXPECT_EQ(r.velocity, s.normal_velocity);
  EXPECT_EQ(r.pressure, s.pressure);
  // a contact between different materials at equal u and p is also left alone
  const RiemannSide other_material{2785.0, 2.5e9, 123.4, 5328.0, 1.338};
  const RiemannSolution c = DukowiczSolver().solve(s, other_material);
  EXPECT_EQ(c.velocity, s.normal_velocity);
  EXPECT_EQ(c.pressure, s.pressure);
}

TEST(DukowiczSolver, CoincidentVerticesGiveTheVertexState) {
  // d = 0 and dP = 0: both curves have their extremum at the same (w, p); branch A's closed
  // form is 0/0 there. Left and right expand at exactly a/(2A) each.
  const RiemannSide left{1.0, 1.0, -0.5, 1.0, 1.0}, right{1.0, 1.0, 0.5, 1.0, 1.0};
  const RiemannSolution s = DukowiczSolver().solve(left, right);
  EXPECT_EQ(s.velocity, 0.0);
  EXPECT_DOUBLE_EQ(s.pressure, 1.0 - 0.25);  // PLMIN = p - rho a^2 / (4A)
}

// --- factory

TEST(RiemannFactory, MakesTheDukowiczSolverByName) {
  const std::unique_ptr<RiemannSolver> solver = make_riemann_solver("dukowicz");
  ASSERT_NE(solver, nullptr);
  EXPECT_EQ(solver->name(), "dukowicz");
  const std::vector<std::string> names = riemann_solver_names();
  EXPECT_NE(std::find(names.begin(), names.end(), "dukowicz"), names.end());
  for (const std::string& name : names) EXPECT_EQ(make_riemann_solver(name)->name(), name);
}

TEST(RiemannFactory, UnknownNameThrowsInputErrorListingTheAllowedNames) {
  try {
    make_riemann_solver("roe");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("roe"), std::string::npos) << message;
    for (const std::string& name : riemann_solver_names()) {
      EXPECT_NE(message.find(name), std::string::npos) << message;
    }
  }
}

}  // namespace
}  // namespace tessera
