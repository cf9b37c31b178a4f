#pragma once
// One interface for material strength (paper section 2.2). The deviatoric operator asks a model
// for the shear modulus and the yield stress of a particle's state; models with work or rate
// hardening (Johnson-Cook, Steinberg-Guinan) derive from it and use the fields they need.
#include <limits>
#include <string>

namespace tessera {

struct StrengthState {
  double density;          // [kg/m^3]
  double pressure;         // [Pa]
  double internal_energy;  // [J/kg]
  double plastic_strain;   // equivalent plastic strain [-]
  double strain_rate = 0.0;  // equivalent (von Mises) deviatoric strain rate [1/s]
  double temperature = std::numeric_limits<double>::quiet_NaN();  // [K]; NaN: none
};

class StrengthModel {
 public:
  virtual ~StrengthModel() = default;
  virtual std::string name() const = 0;
  virtual double shear_modulus(const StrengthState& state) const = 0;  // mu = G [Pa]
  virtual double yield_stress(const StrengthState& state) const = 0;   // Y^0 [Pa]
};

// Elastic-perfectly plastic (section 2.2): constant G and Y^0.
class ElasticPerfectlyPlastic final : public StrengthModel {
 public:
  ElasticPerfectlyPlastic(double shear_modulus, double yield_stress)
      : shear_modulus_(shear_modulus), yield_stress_(yield_stress) {}
  std::string name() const override { return "elastic_perfectly_plastic"; }
  double shear_modulus(const StrengthState&) const override { return shear_modulus_; }
  double yield_stress(const StrengthState&) const override { return yield_stress_; }

 private:
  double shear_modulus_, yield_stress_;
};

}  // namespace tessera
