#include "tessera/riemann/dukowicz.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace tessera {

namespace {

// sqrt with its argument clamped at 0 (docs/method.md, "Riemann solver"): round-off can push it
// just below.
double clamped_sqrt(double argument) { return std::sqrt(std::max(0.0, argument)); }

// One side's wave curve p_k(w), a parabola reflected at its extremum (w_vertex, p_vertex):
//   left:  p_L(w) = PLMIN - BL |w - WMAX| (w - WMAX)   (decreasing in w)
//   right: p_R(w) = PRMIN + BR |w - WMIN| (w - WMIN)   (increasing in w)
// For w on the compressive side of the vertex this is p_k + rho_k (a_k + A_k|w - u_k|)|w - u_k|
// (Dukowicz 1985; docs/method.md, "Riemann solver").
struct WaveCurve {
  double curvature;  // B_k = rho_k A_k
  double w_vertex;   // WMAX (left), WMIN (right)
  double p_vertex;   // PLMIN (left), PRMIN (right)
};

// (One division per side: rho a^2 / (4A) is rho a / 2 times the quotient a / (2A).)
WaveCurve left_curve(const RiemannSide& s) {
  const double rho = s.density, a = s.sound_speed, A = s.hugoniot_slope;
  const double half_a_over_A = 0.5 * a / A;
  return {rho * A, s.normal_velocity + half_a_over_A, s.pressure - 0.5 * rho * a * half_a_over_A};
}

WaveCurve right_curve(const RiemannSide& s) {
  const double rho = s.density, a = s.sound_speed, A = s.hugoniot_slope;
  const double half_a_over_A = 0.5 * a / A;
  return {rho * A, s.normal_velocity - half_a_over_A, s.pressure - 0.5 * rho * a * half_a_over_A};
}

double left_pressure(const WaveCurve& c, double w) {
  const double dw = w - c.w_vertex;
  return c.p_vertex - c.curvature * std::abs(dw) * dw;
}

double right_pressure(const WaveCurve& c, double w) {
  const double dw = w - c.w_vertex;
  return c.p_vertex + c.curvature * std::abs(dw) * dw;
}

// Which part of each curve the root lies on, known before solving because p_R - p_L is
// monotone (docs/method.md, "Riemann solver"): A neither curve reflected (WMIN <= u* <= WMAX), B
// both (WMAX <= u* <= WMIN), C the left one (u* > WMAX), D the right one (u* < WMIN).
enum class Branch { A, B, C, D };

Branch classify(double d, double dP, double BL, double BR) {
  if (d >= 0.0) {
    if (-dP - BL * d * d > 0.0) return Branch::D;
    if (BR * d * d - dP < 0.0) return Branch::C;
    return Branch::A;
  }
  if (-dP - BR * d * d > 0.0) return Branch::D;
  if (BL * d * d - dP < 0.0) return Branch::C;
  return Branch::B;
}

}  // namespace

RiemannSolution DukowiczSolver::solve(const RiemannSide& left, const RiemannSide& right) const {
  assert(left.density > 0.0 && right.density > 0.0);
  assert(left.sound_speed >= 0.0 && right.sound_speed >= 0.0);
  assert(left.hugoniot_slope > 0.0 && right.hugoniot_slope > 0.0);

  // Equal velocity and pressure (equal states, or a pure contact): both curves pass through
  // (u, p). Returned exactly, so that uniform regions stay exactly uniform.
  if (left.normal_velocity == right.normal_velocity && left.pressure == right.pressure) {
    return {left.normal_velocity, left.pressure};
  }

  const WaveCurve cl = left_curve(left), cr = right_curve(right);
  const double BL = cl.curvature, BR = cr.curvature;
  const double WMAX = cl.w_vertex, WMIN = cr.w_vertex;
  const double d = WMAX - WMIN;
  const double dP = cl.p_vertex - cr.p_vertex;  // PLMIN - PRMIN

  // u* solves BR |x| x + BL |x - d| (x - d) = dP with x = u* - WMIN. docs/method.md
  // ("Riemann solver") gives the root x of each branch; here the same roots are written as
  // y = x - d/2, the offset of u* from the midpoint of WMIN and WMAX (same square roots, same
  // algebra shifted by d/2). Then a mirrored pair of states (dP = 0, BL = BR, WMIN = -WMAX)
  // gives y = 0 and u* = 0 exactly, where WMIN + x would leave a round-off residue.
  const double h = 0.5 * d;
  double y = 0.0;
  switch (classify(d, dP, BL, BR)) {
    case Branch::A: {  // x = (BL d^2 + dP) / (BL d + sqrt(BR BL d^2 + (BR - BL) dP))
      const double denominator = (BR + BL) * h + clamped_sqrt(BR * BL * d * d + (BR - BL) * dP);
      // d = 0 forces dP = 0 in branch A: both vertices coincide and u* = WMIN = WMAX.
      y = denominator > 0.0 ? (dP - (BR - BL) * h * h) / denominator : 0.0;
      break;
    }
    case Branch::B: {  // e = -d,  x = -(BL e^2 - dP) / (BL e + sqrt(BR BL e^2 - (BR - BL) dP))
      const double e = -d;
      y = (dP - (BL - BR) * h * h) /
          (0.5 * (BR + BL) * e + clamped_sqrt(BR * BL * e * e - (BR - BL) * dP));
      break;
    }
    case Branch::C:  // x = (BL d + sqrt((BR + BL) dP - BR BL d^2)) / (BR + BL)
      y = ((BL - BR) * h + clamped_sqrt((BR + BL) * dP - BR * BL * d * d)) / (BR + BL);
      break;
    case Branch::D:  // x = (BL d - sqrt(-(BR + BL) dP - BR BL d^2)) / (BR + BL)
      y = ((BL - BR) * h - clamped_sqrt(-(BR + BL) * dP - BR * BL * d * d)) / (BR + BL);
      break;
  }

  const double u_star = 0.5 * (WMIN + WMAX) + y;  // = WMIN + x
  // p* = average of both curves at u*: they agree up to round-off.
  const double p_star = 0.5 * (right_pressure(cr, u_star) + left_pressure(cl, u_star));
  return {u_star, p_star};
}

}  // namespace tessera
