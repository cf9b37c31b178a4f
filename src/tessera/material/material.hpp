#pragma once
// A material: a name, its equation of state, the Hugoniot slope its Riemann problems use,
// optionally a strength model with its yield criterion, a temperature model and a tensile
// failure criterion.
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "tessera/eos/equation_of_state.hpp"
#include "tessera/material/temperature.hpp"
#include "tessera/material/tensile_failure.hpp"
#include "tessera/strength/strength_model.hpp"
#include "tessera/strength/yield_criterion.hpp"

namespace tessera {

struct Material {
  std::string name;
  std::shared_ptr<const EquationOfState> eos;
  double hugoniot_slope = 1.0;  // A in the Dukowicz solver (docs/method.md, "Riemann solver")
  // Strength (section 2.2); none for a fluid.
  std::shared_ptr<const StrengthModel> strength;
  YieldCriterion yield_criterion = YieldCriterion::paper;
  // Temperature, when the material gives a specific heat (material/temperature.hpp).
  std::shared_ptr<const TemperatureModel> temperature;
  // Spall ([material.failure]); none: the material never fails.
  std::optional<TensileFailure> failure;

  bool has_strength() const { return strength != nullptr; }
  // T [K] of a state; NaN for a material without a specific heat.
  double temperature_of(double density, double internal_energy) const {
    return temperature ? temperature->temperature(density, internal_energy)
                       : std::numeric_limits<double>::quiet_NaN();
  }
};

using MaterialTable = std::vector<Material>;

// A fluid: an equation of state and its own default Hugoniot slope, no strength.
inline Material fluid_material(std::string name, std::shared_ptr<const EquationOfState> eos) {
  Material m;
  m.name = std::move(name);
  m.hugoniot_slope = eos->default_hugoniot_slope();
  m.eos = std::move(eos);
  return m;
}

}  // namespace tessera
