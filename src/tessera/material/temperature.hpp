#pragma once
// Temperature from the equation of state's state (docs/method.md, "Temperature"): with the
// specific heat c_v and the room temperature T_room of a material,
//   T = T_room + (e - e_s(rho)) / c_v,
// e_s(rho) the energy on the isentrope through the reference state (rho0, e = 0), so that
// e - e_s is the thermal part of e: adiabatic elastic compression leaves T at T_room, a shock
// or plastic work heats. For an EOS without a reference state (the ideal gas) all of e is
// thermal: T = e / c_v.
#include <memory>
#include <vector>

#include "tessera/eos/equation_of_state.hpp"

namespace tessera {

class TemperatureModel {
 public:
  // Tabulates e_s and its slope on [rho0 / 2, 4 rho0] (RK4 on de/d(log rho) = p / rho, 400
  // steps per factor of 2 in density).
  TemperatureModel(const EquationOfState& eos, double specific_heat, double room_temperature);

  double temperature(double density, double internal_energy) const;
  double specific_heat() const { return specific_heat_; }
  double room_temperature() const { return room_temperature_; }
  // e_s(rho), cubic Hermite between the table's points, constant beyond its ends.
  double isentrope_energy(double density) const;

 private:
  double specific_heat_, room_temperature_;
  double log_rho_min_ = 0.0, log_step_ = 0.0;  // the table is uniform in log(rho)
  std::vector<double> isentrope_;             // e_s at the table's densities
  std::vector<double> slope_;                 // de_s / d(log rho) = p / rho there
};

}  // namespace tessera
