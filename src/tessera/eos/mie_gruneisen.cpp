#include "tessera/eos/mie_gruneisen.hpp"

#include <algorithm>

namespace tessera {

namespace {
constexpr double kMinSoundSpeedFraction = 1e-6;  // floor of c^2 as a fraction of c0^2
constexpr double kLargestCompression = 0.95;     // eta s, beyond which the Hugoniot is continued
}  // namespace

MieGruneisen::MieGruneisen(double reference_density, double bulk_sound_speed,
                           double hugoniot_slope, double gruneisen_gamma, double min_pressure)
    : rho0_(reference_density),
      c0_(bulk_sound_speed),
      s_(hugoniot_slope),
      gamma0_(gruneisen_gamma),
      min_pressure_(min_pressure) {}

MieGruneisen::Reference MieGruneisen::reference(double density) const {
  const double k = rho0_ * c0_ * c0_;
  if (density < rho0_) {  // expansion: p = rho0 c0^2 mu + Gamma0 rho0 e
    return {k * (density / rho0_ - 1.0), 0.0, c0_ * c0_};
  }
  // The Hugoniot in eta; d eta / d rho = rho0 / rho^2.
  auto hugoniot = [&](double eta, double& p, double& dp_deta) {
    const double r = 1.0 - s_ * eta;
    p = k * eta / (r * r);
    dp_deta = k * (1.0 + s_ * eta) / (r * r * r);
  };
  const double eta = 1.0 - rho0_ / density;
  const double eta_max = kLargestCompression / s_;
  double p, dp_deta;
  if (eta <= eta_max) {
    hugoniot(eta, p, dp_deta);
  } else {  // continued along its tangent at eta_max
    double p_max;
    hugoniot(eta_max, p_max, dp_deta);
    p = p_max + dp_deta * (eta - eta_max);
  }
  const double e = p * eta / (2.0 * rho0_);
  const double de_deta = (dp_deta * eta + p) / (2.0 * rho0_);
  const double deta_drho = rho0_ / (density * density);
  return {p, e, (dp_deta - gamma0_ * rho0_ * de_deta) * deta_drho};
}

double MieGruneisen::pressure_off(const Reference& ref, double internal_energy) const {
  return std::max(min_pressure_, ref.pressure + gamma0_ * rho0_ * (internal_energy - ref.energy));
}

double MieGruneisen::pressure(double density, double internal_energy) const {
  return pressure_off(reference(density), internal_energy);
}

// Eq. (20): c^2 = (dp/drho)_e + p / rho^2 (dp/de)_rho, (dp/de)_rho = Gamma0 rho0.
double MieGruneisen::sound_speed_squared(double density, double internal_energy) const {
  const Reference ref = reference(density);  // once: pressure and slope from it
  const double p = pressure_off(ref, internal_energy);
  const double c2 = ref.dp_drho_at_fixed_e + p / (density * density) * gamma0_ * rho0_;
  return std::max(kMinSoundSpeedFraction * c0_ * c0_, c2);
}

double MieGruneisen::internal_energy_from_pressure(double density, double pressure) const {
  const Reference ref = reference(density);
  return ref.energy + (pressure - ref.pressure) / (gamma0_ * rho0_);
}

}  // namespace tessera
