#include "tessera/strength/yield_criterion.hpp"

#include <cmath>

namespace tessera {

double deviator_norm_squared(YieldCriterion criterion, double s_xx, double s_yy, double s_xy) {
  const double in_plane = s_xx * s_xx + s_yy * s_yy + 2.0 * s_xy * s_xy;  // eq. (16)
  if (criterion == YieldCriterion::paper) return in_plane;
  const double s_zz = -(s_xx + s_yy);
  return in_plane + s_zz * s_zz;
}

double von_mises_stress(double s_xx, double s_yy, double s_xy) {
  return std::sqrt(1.5 * deviator_norm_squared(YieldCriterion::plane_strain_von_mises, s_xx, s_yy, s_xy));
}

double radial_return(YieldCriterion criterion, double yield_stress, double shear_modulus,
                     double& s_xx, double& s_yy, double& s_xy) {
  const double norm_squared = deviator_norm_squared(criterion, s_xx, s_yy, s_xy);
  const double radius = std::sqrt(2.0 / 3.0) * yield_stress;
  // Well inside the yield surface (most elastic cells), no square root is needed; the margin
  // is far above round-off, so the test below decides every case as before.
  if (norm_squared < (1.0 - 1e-9) * radius * radius) return 0.0;
  const double norm = std::sqrt(norm_squared);
  if (norm <= radius) return 0.0;
  const double scale = radius / norm;  // eq. (44)
  s_xx *= scale;
  s_yy *= scale;
  s_xy *= scale;
  // Equivalent stress sqrt(3/2)|s| exceeds Y by 3 G times the plastic strain increment.
  return std::sqrt(1.5) * (norm - radius) / (3.0 * shear_modulus);
}

}  // namespace tessera
