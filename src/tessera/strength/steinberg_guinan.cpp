#include "tessera/strength/steinberg_guinan.hpp"

#include <algorithm>
#include <cmath>

namespace tessera {

double SteinbergGuinan::melt_temperature(double density) const {
  const double eta = density / p_.reference_density;
  return p_.melt_temperature * std::exp(2.0 * p_.melt_exponent * (1.0 - 1.0 / eta)) *
         std::pow(eta, 2.0 * (p_.melt_gruneisen_gamma - p_.melt_exponent - 1.0 / 3.0));
}

bool SteinbergGuinan::molten(const StrengthState& state) const {
  return p_.melts && std::isfinite(state.temperature) &&
         state.temperature >= melt_temperature(state.density);
}

double SteinbergGuinan::thermal_term(const StrengthState& state) const {
  return std::isfinite(state.temperature)
             ? p_.temperature_coefficient * (state.temperature - p_.reference_temperature)
             : 0.0;
}

double SteinbergGuinan::shear_modulus(const StrengthState& state) const {
  if (molten(state)) return 0.0;
  const double compression = std::cbrt(p_.reference_density / state.density);  // eta^(-1/3)
  return p_.shear_modulus *
         std::max(0.0, 1.0 + p_.pressure_coefficient * state.pressure * compression + thermal_term(state));
}

double SteinbergGuinan::yield_stress(const StrengthState& state) const {
  if (molten(state)) return 0.0;
  const double strain = std::max(0.0, state.plastic_strain) + p_.initial_plastic_strain;
  const double hardened = std::min(
      p_.yield_stress * std::pow(1.0 + p_.hardening_coefficient * strain, p_.hardening_exponent),
      p_.max_yield_stress);
  const double compression = std::cbrt(p_.reference_density / state.density);
  return hardened * std::max(0.0, 1.0 + p_.yield_pressure_coefficient * state.pressure * compression +
                                      thermal_term(state));
}

}  // namespace tessera
