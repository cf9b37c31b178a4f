#pragma once
// One interface for every equation of state p = p(rho, e) (paper section 2.3).
// Each EOS derives from it and is read from a deck in setup/materials_from_deck.cpp.
#include <limits>
#include <string>

namespace tessera {

class EquationOfState {
 public:
  virtual ~EquationOfState() = default;

  virtual std::string name() const = 0;

  // Pressure [Pa] from density [kg/m^3] and specific internal energy [J/kg], already clamped
  // at min_pressure().
  virtual double pressure(double density, double internal_energy) const = 0;

  // Square of the sound speed, eq. (20): c^2 = (dp/drho)_e + p/rho^2 (dp/de)_rho, floored at a
  // small positive value so that a state in strong tension still has a usable signal speed.
  virtual double sound_speed_squared(double density, double internal_energy) const = 0;

  // Inverse of pressure() in e at fixed density; used to set up initial states given p.
  virtual double internal_energy_from_pressure(double density, double pressure) const = 0;

  // The density of the reference state (zero pressure and energy) [kg/m^3]; 0 for an EOS
  // without one (the ideal gas, whose e is all thermal).
  virtual double reference_density() const { return 0.0; }

  // The tension limit: the lowest pressure the material can carry (0 for a gas).
  virtual double min_pressure() const { return -std::numeric_limits<double>::infinity(); }

  // Slope A of the shock Hugoniot used by the Dukowicz Riemann solver when the material does
  // not give one: (gamma + 1)/2, the strong-shock limit of a gas (docs/method.md, "Riemann
  // solver").
  virtual double default_hugoniot_slope() const = 0;
};

}  // namespace tessera
