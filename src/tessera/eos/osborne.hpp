#pragma once
// The quadratic Osborne EOS of the paper, eqs. (18)-(19), with the sound speed of eqs. (20),
// (22) and (23). With eta = rho/rho0 - 1 and E' = rho0 e (energy per reference volume),
//   p_osb = [a1 eta + a_bar eta^2 + E'(b0 + b1 eta + b2 eta^2) + E'^2 (c0 + c1 eta)] / (E' + e0),
// a_bar = a2 in compression (eta >= 0) and a2* in tension, and p = max(p_min, p_osb).
#include "tessera/eos/equation_of_state.hpp"

namespace tessera {

// The paper's unit system for Osborne parameters (section 4.2.1): g, cm, us, so that
// pressure and E' are in Mbar, e in (cm/us)^2 = 1e8 J/kg and c in cm/us = 1e4 m/s.
namespace paper_units {
constexpr double kPascalPerMbar = 1e11;               // pressure and E'
constexpr double kKgPerCubicMetrePerGramPerCc = 1e3;  // density
}  // namespace paper_units

// The Osborne parameters as the paper prints them, in g-cm-us units. Eq. (18) is a ratio of
// Mbar^2 to Mbar: a1, a2, a2_star in Mbar^2; b0, b1, b2, e0 and p_min in Mbar; c0, c1
// dimensionless; rho0 in g/cm^3. (b0/e0 is the Grueneisen gamma at the reference state.)
struct OsborneParameters {
  double a1, a2, a2_star;
  double b0, b1, b2;
  double c0, c1;
  double e0;
  double rho0;
  double p_min;
};

class Osborne final : public EquationOfState {
 public:
  // parameters in the paper's units (converted to SI here); hugoniot_slope S [-] of the
  // material's U_s = c0 + S u_p fit, which the Osborne fit does not provide.
  Osborne(const OsborneParameters& parameters, double hugoniot_slope);
  std::string name() const override { return "osborne"; }
  double pressure(double density, double internal_energy) const override;
  // Eq. (20) with (22) and (23), evaluated on the unclamped p_osb even where p is clamped at
  // p_min (there the clamped p has no density derivative, which would give no signal speed),
  // so c^2 is continuous across the tension limit. Floored at 1e-6 of the reference c0^2.
  double sound_speed_squared(double density, double internal_energy) const override;
  // The root of eq. (18), quadratic in E' at fixed eta, on the branch through E' = 0 at the
  // reference state; NaN if no energy gives this pressure at this density, or if the state is
  // outside the fit's range c0 + c1 eta > 0 (eta > -0.91 for beryllium).
  double internal_energy_from_pressure(double density, double pressure) const override;
  double min_pressure() const override { return p_min_; }
  double default_hugoniot_slope() const override { return hugoniot_slope_; }

  double reference_density() const override { return rho0_; }
  // c0 = sqrt(a1 / (rho0 e0)) [m/s]: eq. (20) at the reference state (eta = 0, E' = 0).
  double reference_sound_speed() const;

 private:
  double compression(double density) const { return density / rho0_ - 1.0; }  // eta
  double quadratic_coefficient(double eta) const { return eta >= 0.0 ? a2_ : a2_star_; }
  double unclamped_pressure(double eta, double energy_density) const;  // eq. (18)

  double a1_, a2_, a2_star_;  // Pa^2
  double b0_, b1_, b2_;       // Pa
  double c0_, c1_;            // -
  double e0_;                 // Pa
  double rho0_;               // kg/m^3
  double p_min_;              // Pa
  double hugoniot_slope_;
};

}  // namespace tessera
