#include "tessera/strength/johnson_cook.hpp"

#include <algorithm>
#include <cmath>

namespace tessera {

double JohnsonCook::yield_stress(const StrengthState& state) const {
  const double hardening =
      p_.yield_stress + p_.hardening_modulus * std::pow(std::max(0.0, state.plastic_strain), p_.hardening_exponent);
  const double rate = 1.0 + p_.strain_rate_coefficient *
                                std::log(std::max(1.0, state.strain_rate / p_.reference_strain_rate));
  double thermal = 1.0;
  if (p_.thermal_softening && std::isfinite(state.temperature)) {
    const double homologous = std::clamp(
        (state.temperature - p_.room_temperature) / (p_.melt_temperature - p_.room_temperature), 0.0, 1.0);
    thermal = 1.0 - std::pow(homologous, p_.thermal_softening_exponent);
  }
  return std::max(0.0, hardening * rate * thermal);
}

}  // namespace tessera
