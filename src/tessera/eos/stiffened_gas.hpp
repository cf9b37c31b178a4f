#pragma once
// The paper's stiffened gas, eq. (17): p = c0^2 (rho - rho0) + (gamma0 - 1) rho e,
// sound speed eq. (21). A fair model of a solid near its reference density.
#include "tessera/eos/equation_of_state.hpp"

namespace tessera {

class StiffenedGas final : public EquationOfState {
 public:
  // reference_density rho0 [kg/m^3], bulk_sound_speed c0 [m/s], gruneisen_gamma gamma0 [-],
  // hugoniot_slope S of U_s = c0 + S u_p [-], tension limit p_min [Pa] (may be -infinity).
  StiffenedGas(double reference_density, double bulk_sound_speed, double gruneisen_gamma,
               double hugoniot_slope, double min_pressure);
  std::string name() const override { return "stiffened_gas"; }
  double pressure(double density, double internal_energy) const override;
  double sound_speed_squared(double density, double internal_energy) const override;
  double internal_energy_from_pressure(double density, double pressure) const override;
  double min_pressure() const override { return min_pressure_; }
  double default_hugoniot_slope() const override { return hugoniot_slope_; }

  double reference_density() const override { return rho0_; }
  double bulk_sound_speed() const { return c0_; }
  double gruneisen_gamma() const { return gamma0_; }

 private:
  double rho0_, c0_, gamma0_, hugoniot_slope_, min_pressure_;
};

}  // namespace tessera
