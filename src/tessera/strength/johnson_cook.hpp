#pragma once
// Johnson-Cook strength (G. R. Johnson & W. H. Cook, 7th Int. Symp. on Ballistics, 1983):
//   Y = (A + B eps_p^n) (1 + C ln(max(1, epsdot / epsdot_0))) (1 - T*^m),
//   T* = (T - T_room) / (T_melt - T_room) clamped to [0, 1],
// with a constant shear modulus. eps_p is the equivalent plastic strain, epsdot the
// equivalent strain rate; without thermal softening (no m) the last factor is 1. The radial
// return is made against this Y of the step's state, and the plastic work is Y d(eps_p) with
// the same Y (docs/method.md, "Strength models").
#include "tessera/strength/strength_model.hpp"

namespace tessera {

struct JohnsonCookParameters {
  double shear_modulus = 0.0;          // G [Pa]
  double yield_stress = 0.0;           // A [Pa]
  double hardening_modulus = 0.0;      // B [Pa]
  double hardening_exponent = 1.0;     // n [-]
  double strain_rate_coefficient = 0.0;  // C [-]
  double reference_strain_rate = 1.0;  // epsdot_0 [1/s]
  bool thermal_softening = false;      // whether the (1 - T*^m) factor applies
  double thermal_softening_exponent = 1.0;  // m [-]
  double room_temperature = 293.15;    // T_room [K]
  double melt_temperature = 0.0;       // T_melt [K]
};

class JohnsonCook final : public StrengthModel {
 public:
  explicit JohnsonCook(const JohnsonCookParameters& parameters) : p_(parameters) {}
  std::string name() const override { return "johnson_cook"; }
  double shear_modulus(const StrengthState&) const override { return p_.shear_modulus; }
  double yield_stress(const StrengthState& state) const override;
  const JohnsonCookParameters& parameters() const { return p_; }

 private:
  JohnsonCookParameters p_;
};

}  // namespace tessera
