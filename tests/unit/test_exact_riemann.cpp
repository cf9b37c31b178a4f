// Exact Riemann solver (Toro ch. 4) for the ideal and the stiffened gas (docs/method.md,
// "Reference solutions for the tests"):
// Toro's published star states, the Sod similarity profile, and for the stiffened gas the
// Rankine-Hugoniot conditions across each computed shock and the isentrope across each fan.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "tessera/core/error.hpp"
#include "tessera/riemann/exact_riemann.hpp"

namespace tessera {
namespace {

constexpr double kGamma = 1.4;

// Water as a stiffened gas in Toro's form, SI.
constexpr double kWaterGamma = 4.4;
constexpr double kWaterPinf = 6e8;

double sound_speed(const ExactGasState& s, double gamma, double p_inf) {
  return std::sqrt(gamma * (s.pressure + p_inf) / s.density);
}

void expect_same_state(const ExactGasState& a, const ExactGasState& b, double rel_tol) {
  EXPECT_NEAR(a.density, b.density, rel_tol * std::abs(b.density));
  EXPECT_NEAR(a.velocity, b.velocity, rel_tol * (std::abs(b.velocity) + 1.0));
  EXPECT_NEAR(a.pressure, b.pressure, rel_tol * std::abs(b.pressure));
}

// Across a shock between the upstream and the star-side state: the speed that conserves mass,
// the jump of sample() at that speed, and conservation of momentum and total energy, with
// e = (p + gamma p_inf) / ((gamma - 1) rho) (Toro's stiffened gas).
void expect_rankine_hugoniot(const ExactRiemannProblem& problem, const ExactGasState& upstream,
                             const ExactGasState& star, double gamma, double p_inf) {
  const double S = (star.density * star.velocity - upstream.density * upstream.velocity) /
                   (star.density - upstream.density);
  const bool right_facing = S > problem.star_velocity();
  const double dxi = 1e-9 * (std::abs(S) + sound_speed(upstream, gamma, p_inf));
  expect_same_state(problem.sample(right_facing ? S + dxi : S - dxi), upstream, 1e-12);
  expect_same_state(problem.sample(right_facing ? S - dxi : S + dxi), star, 1e-12);

  auto momentum_flux = [&](const ExactGasState& s) {
    const double v = s.velocity - S;
    return s.density * v * v + s.pressure;
  };
  auto energy_flux = [&](const ExactGasState& s) {
    const double v = s.velocity - S;
    const double e = (s.pressure + gamma * p_inf) / ((gamma - 1.0) * s.density);
    return s.density * v * (e + s.pressure / s.density + 0.5 * v * v);
  };
  const double v = upstream.velocity - S;
  const double momentum_scale = upstream.density * v * v + std::abs(upstream.pressure) + p_inf;
  EXPECT_NEAR(momentum_flux(star), momentum_flux(upstream), 1e-10 * momentum_scale);
  EXPECT_NEAR(energy_flux(star), energy_flux(upstream), 1e-10 * std::abs(energy_flux(upstream)));
}

// Inside a centred fan: on the characteristic (u -+ a = xi), on the Riemann invariant of the
// other family and on the isentrope (p + p_inf) / rho^gamma of the state the fan starts from.
void expect_in_fan(const ExactGasState& s, double xi, const ExactGasState& head_state, bool left,
                   double gamma, double p_inf) {
  const double a = sound_speed(s, gamma, p_inf), a0 = sound_speed(head_state, gamma, p_inf);
  const double sign = left ? 1.0 : -1.0;
  const double scale = std::abs(head_state.velocity) + a0;
  EXPECT_NEAR(s.velocity - sign * a, xi, 1e-12 * scale);
  EXPECT_NEAR(s.velocity + sign * 2.0 * a / (gamma - 1.0),
              head_state.velocity + sign * 2.0 * a0 / (gamma - 1.0), 1e-12 * scale);
  EXPECT_NEAR((s.pressure + p_inf) / std::pow(s.density, gamma),
              (head_state.pressure + p_inf) / std::pow(head_state.density, gamma),
              1e-12 * (head_state.pressure + p_inf) / std::pow(head_state.density, gamma));
}

TEST(ExactRiemann, SodStarState) {
  // p* = 0.30313, u* = 0.92745 (Toro Table 4.3, Test 1).
  const ExactRiemannProblem sod({1.0, 0.0, 1.0}, {0.125, 0.0, 0.1}, kGamma);
  EXPECT_NEAR(sod.star_pressure(), 0.30313, 5e-6);
  EXPECT_NEAR(sod.star_velocity(), 0.92745, 5e-6);
}

TEST(ExactRiemann, ToroTable43StarStates) {
  // Toro's Table 4.1 data and Table 4.3 exact p*, u*, rho*_L, rho*_R, printed to 5-6 figures:
  // matched to 2e-5 relative, except Test 2's p* = 0.00189 and rho* = 0.02185 (3-4 figures).
  struct Case {
    ExactGasState left, right;
    double p, u, rho_left, rho_right, rel_tol;
  };
  const std::vector<Case> cases = {
      {{1.0, 0.0, 1.0}, {0.125, 0.0, 0.1}, 0.30313, 0.92745, 0.42632, 0.26557, 2e-5},
      {{1.0, -2.0, 0.4}, {1.0, 2.0, 0.4}, 0.00189, 0.0, 0.02185, 0.02185, 3e-3},
      {{1.0, 0.0, 1000.0}, {1.0, 0.0, 0.01}, 460.894, 19.5975, 0.57506, 5.99924, 2e-5},
      {{1.0, 0.0, 0.01}, {1.0, 0.0, 100.0}, 46.0950, -6.19633, 5.99242, 0.57511, 2e-5},
      {{5.99924, 19.5975, 460.894}, {5.99242, -6.19633, 46.0950}, 1691.64, 8.68975, 14.2823,
       31.0426, 2e-5},
  };
  int test = 0;
  for (const Case& c : cases) {
    SCOPED_TRACE(++test);
    const ExactRiemannProblem problem(c.left, c.right, kGamma);
    const double u = problem.star_velocity();
    EXPECT_NEAR(problem.star_pressure(), c.p, c.rel_tol * c.p);
    EXPECT_NEAR(u, c.u, 2e-5 * std::abs(c.u) + 1e-12);
    EXPECT_NEAR(problem.sample(u - 1e-9).density, c.rho_left, c.rel_tol * c.rho_left);
    EXPECT_NEAR(problem.sample(u + 1e-9).density, c.rho_right, c.rel_tol * c.rho_right);
  }
}

TEST(ExactRiemann, SodProfile) {
  const ExactGasState left{1.0, 0.0, 1.0}, right{0.125, 0.0, 0.1};
  const ExactRiemannProblem sod(left, right, kGamma);
  const ExactGasState star_left{0.42632, 0.92745, 0.30313}, star_right{0.26557, 0.92745, 0.30313};
  // Undisturbed ahead of the head of the fan (xi = -a_L = -1.18322) and of the shock.
  expect_same_state(sod.sample(-1.2), left, 0.0);
  expect_same_state(sod.sample(1.8), right, 0.0);
  // Rarefaction fan between -1.18322 and its tail u* - a*_L = -0.07027.
  for (double xi : {-1.18, -1.0, -0.5, -0.1, -0.071}) {
    SCOPED_TRACE(xi);
    expect_in_fan(sod.sample(xi), xi, left, true, kGamma, 0.0);
  }
  // Star regions either side of the contact at u* = 0.92745, against Toro's Table 4.3.
  for (double xi : {-0.07, 0.0, 0.5, 0.92}) expect_same_state(sod.sample(xi), star_left, 2e-5);
  for (double xi : {0.93, 1.0, 1.5, 1.752}) expect_same_state(sod.sample(xi), star_right, 2e-5);
  // The shock at S = 1.75216.
  EXPECT_DOUBLE_EQ(sod.sample(1.75215).density, sod.sample(0.93).density);
  EXPECT_DOUBLE_EQ(sod.sample(1.75217).density, right.density);
  expect_rankine_hugoniot(sod, right, sod.sample(1.0), kGamma, 0.0);
}

TEST(ExactRiemann, StiffenedGasShockAndFanAreConsistent) {
  // Water at 1 GPa expanding into water at 1 bar: a left fan and a right shock.
  const ExactGasState left{1000.0, 0.0, 1e9}, right{1000.0, 0.0, 1e5};
  const ExactRiemannProblem water(left, right, kWaterGamma, kWaterPinf);
  const double u = water.star_velocity();
  EXPECT_GT(u, 0.0);
  EXPECT_GT(water.star_pressure(), right.pressure);
  EXPECT_LT(water.star_pressure(), left.pressure);
  expect_rankine_hugoniot(water, right, water.sample(u + 1e-9), kWaterGamma, kWaterPinf);
  const double head = -sound_speed(left, kWaterGamma, kWaterPinf);
  const double tail = u - sound_speed(water.sample(u - 1e-9), kWaterGamma, kWaterPinf);
  for (double f : {0.01, 0.3, 0.7, 0.99}) {
    const double xi = head + f * (tail - head);
    SCOPED_TRACE(xi);
    expect_in_fan(water.sample(xi), xi, left, true, kWaterGamma, kWaterPinf);
  }
}

TEST(ExactRiemann, StiffenedGasTwoShocksSatisfyRankineHugoniot) {
  // Unequal water blocks colliding at 300 m/s: a shock into each.
  const ExactGasState left{1000.0, 200.0, 1e5}, right{1100.0, -100.0, 5e7};
  const ExactRiemannProblem impact(left, right, kWaterGamma, kWaterPinf);
  const double u = impact.star_velocity();
  expect_rankine_hugoniot(impact, left, impact.sample(u - 1e-9), kWaterGamma, kWaterPinf);
  expect_rankine_hugoniot(impact, right, impact.sample(u + 1e-9), kWaterGamma, kWaterPinf);
}

TEST(ExactRiemann, StiffenedGasDoubleRarefactionReachesTension) {
  // Water pulled apart at +-100 m/s: p* < 0 (p* + p_inf > 0), a fan each side, u* = 0.
  const ExactGasState left{1000.0, -100.0, 1e5}, right{1000.0, 100.0, 1e5};
  const ExactRiemannProblem pull(left, right, kWaterGamma, kWaterPinf);
  EXPECT_LT(pull.star_pressure(), 0.0);
  EXPECT_GT(pull.star_pressure() + kWaterPinf, 0.0);
  EXPECT_NEAR(pull.star_velocity(), 0.0, 1e-12 * sound_speed(left, kWaterGamma, kWaterPinf));
  const double a = sound_speed(left, kWaterGamma, kWaterPinf);
  expect_in_fan(pull.sample(-100.0 - 0.9 * a), -100.0 - 0.9 * a, left, true, kWaterGamma,
                kWaterPinf);
  expect_in_fan(pull.sample(100.0 + 0.9 * a), 100.0 + 0.9 * a, right, false, kWaterGamma,
                kWaterPinf);
}

TEST(ExactRiemann, RejectsVacuumAndNonPhysicalStates) {
  EXPECT_THROW(ExactRiemannProblem({1.0, -10.0, 0.1}, {1.0, 10.0, 0.1}, kGamma), InputError);
  EXPECT_THROW(ExactRiemannProblem({0.0, 0.0, 1.0}, {1.0, 0.0, 1.0}, kGamma), InputError);
  EXPECT_THROW(ExactRiemannProblem({1.0, 0.0, -1.0}, {1.0, 0.0, 1.0}, kGamma), InputError);
  EXPECT_THROW(ExactRiemannProblem({1.0, 0.0, 1.0}, {1.0, 0.0, 1.0}, 1.0), InputError);
}

}  // namespace
}  // namespace tessera
