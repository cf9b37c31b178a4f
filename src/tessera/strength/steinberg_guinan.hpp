#pragma once
// Steinberg-Guinan strength (D. J. Steinberg, S. G. Cochran & M. W. Guinan, J. Appl. Phys. 51,
// 1498, 1980), with eta = rho / rho0 and T_ref the material's room temperature:
//   G = G0 [1 + (G'_p/G0) p eta^(-1/3) + (G'_T/G0) (T - T_ref)],
//   Y = min(Y0 [1 + beta (eps_p + eps_i)]^n, Y_max) [1 + (Y'_p/Y0) p eta^(-1/3)
//                                                   + (G'_T/G0) (T - T_ref)],
// each bracket floored at 0, and G = Y = 0 at and above the melt temperature
//   T_m = T_m0 exp(2 a (1 - 1/eta)) eta^(2 (gamma0 - a - 1/3))   (Lindemann's law).
// Without a temperature (no specific heat) the thermal term and melting are left out. The
// radial return is made against this Y of the step's state and the plastic work is Y d(eps_p)
// with the same Y (docs/method.md, "Strength models").
#include "tessera/strength/strength_model.hpp"

namespace tessera {

struct SteinbergGuinanParameters {
  double shear_modulus = 0.0;            // G0 [Pa]
  double yield_stress = 0.0;             // Y0 [Pa]
  double max_yield_stress = 0.0;         // Y_max [Pa], the work-hardening cap
  double hardening_coefficient = 0.0;    // beta [-]
  double hardening_exponent = 1.0;       // n [-]
  double initial_plastic_strain = 0.0;   // eps_i [-]
  double pressure_coefficient = 0.0;     // G'_p / G0 [1/Pa]
  double yield_pressure_coefficient = 0.0;  // Y'_p / Y0 [1/Pa]
  double temperature_coefficient = 0.0;  // G'_T / G0 [1/K] (negative: softening)
  double reference_density = 0.0;        // rho0 [kg/m^3], the EOS's
  double reference_temperature = 293.15;  // T_ref [K], the material's room temperature
  bool melts = false;                    // whether T_m applies
  double melt_temperature = 0.0;         // T_m0 [K]
  double melt_exponent = 0.0;            // a [-]
  double melt_gruneisen_gamma = 0.0;     // gamma0 [-]
};

class SteinbergGuinan final : public StrengthModel {
 public:
  explicit SteinbergGuinan(const SteinbergGuinanParameters& parameters) : p_(parameters) {}
  std::string name() const override { return "steinberg_guinan"; }
  double shear_modulus(const StrengthState& state) const override;
  double yield_stress(const StrengthState& state) const override;
  // T_m(eta) [K].
  double melt_temperature(double density) const;
  const SteinbergGuinanParameters& parameters() const { return p_; }

 private:
  bool molten(const StrengthState& state) const;
  double thermal_term(const StrengthState& state) const;  // (G'_T/G0)(T - T_ref), 0 without T

  SteinbergGuinanParameters p_;
};

}  // namespace tessera
