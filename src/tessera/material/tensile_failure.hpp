#pragma once
// Spall: a tensile failure criterion per material ([material.failure]; docs/method.md,
// "Spall"). A particle fails, once and for all, when its mean stress -p exceeds the spall
// strength or, optionally, its largest principal stress exceeds a limit. A failed particle
// carries no tension (its pressure is floored at 0) and no deviatoric stress, and its faces
// part as frictionless interfaces do (compression only).
#include <limits>

namespace tessera {

struct TensileFailure {
  double spall_strength = std::numeric_limits<double>::infinity();          // [Pa], on -p
  double principal_stress_limit = std::numeric_limits<double>::infinity();  // [Pa], on sigma_1

  // Whether the stress sigma = -p I + s fails the criterion. s_zz = -(s_xx + s_yy): the
  // deviator is traceless (section 2.2), so the mean stress is -p.
  bool fails(double pressure, double s_xx, double s_yy, double s_xy) const;
  // The largest principal stress of sigma = -p I + s, the out-of-plane one included.
  static double largest_principal_stress(double pressure, double s_xx, double s_yy, double s_xy);
};

}  // namespace tessera
