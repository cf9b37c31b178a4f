#pragma once
// Mie-Grueneisen equation of state on the shock Hugoniot of a linear U_s = c0 + s u_p
// reference (docs/method.md, "Mie-Grueneisen"), the form AUTODYN's "shock" EOS and LS-DYNA's
// *EOS_GRUNEISEN use (without the latter's quadratic and cubic terms), with Gamma rho = Gamma0
// rho0 constant:
//   compression, eta = 1 - rho0/rho >= 0:
//     p_H = rho0 c0^2 eta / (1 - s eta)^2,   e_H = p_H eta / (2 rho0)   (the Hugoniot from rest)
//     p   = p_H + Gamma0 rho0 (e - e_H)
//   expansion, mu = rho/rho0 - 1 < 0:
//     p   = rho0 c0^2 mu + Gamma0 rho0 e
// Beyond eta = 0.95/s (compression above ~3.9 rho0 for aluminium) the linear Hugoniot has no
// meaning and p_H would diverge: the reference is continued linearly from there.
#include "tessera/eos/equation_of_state.hpp"

namespace tessera {

class MieGruneisen final : public EquationOfState {
 public:
  // reference_density rho0 [kg/m^3], bulk_sound_speed c0 [m/s], hugoniot_slope s [-],
  // gruneisen_gamma Gamma0 [-] (the Grueneisen parameter itself: not the stiffened gas's
  // gamma0 of eq. (17), whose Gamma is gamma0 - 1), tension limit [Pa] (may be -infinity).
  MieGruneisen(double reference_density, double bulk_sound_speed, double hugoniot_slope,
               double gruneisen_gamma, double min_pressure);
  std::string name() const override { return "mie_gruneisen"; }
  double pressure(double density, double internal_energy) const override;
  double sound_speed_squared(double density, double internal_energy) const override;
  double internal_energy_from_pressure(double density, double pressure) const override;
  double min_pressure() const override { return min_pressure_; }
  double default_hugoniot_slope() const override { return s_; }
  double reference_density() const override { return rho0_; }

  // The reference curve at `density`: pressure and specific energy, and the derivative of
  // the pressure p_ref + Gamma0 rho0 (e - e_ref) along density at fixed e.
  struct Reference {
    double pressure, energy, dp_drho_at_fixed_e;
  };
  Reference reference(double density) const;

 private:
  // p = p_ref + Gamma0 rho0 (e - e_ref), clamped at the tension limit.
  double pressure_off(const Reference& ref, double internal_energy) const;

  double rho0_, c0_, s_, gamma0_, min_pressure_;
};

}  // namespace tessera
