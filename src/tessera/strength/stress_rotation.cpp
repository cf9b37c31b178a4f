#include "tessera/strength/stress_rotation.hpp"

#include <algorithm>
#include <cmath>

namespace tessera {

StressIncrement rotation_correction(double s_xx, double s_yy, double s_xy, double sin_omega) {
  // cos and sin of omega = asin(sin_omega) in |omega| <= pi/2, without the trigonometry.
  const double s = std::clamp(sin_omega, -1.0, 1.0);
  const double c = std::sqrt(1.0 - s * s);
  const double c2 = c * c, s2 = s * s, sin2 = 2.0 * s * c, cos2 = c2 - s2;
  // eq. (33)
  const double rotated_xx = s_xx * c2 + s_yy * s2 - s_xy * sin2;
  const double rotated_yy = s_xx * s2 + s_yy * c2 + s_xy * sin2;
  const double rotated_xy = 0.5 * (s_xx - s_yy) * sin2 + s_xy * cos2;
  return {rotated_xx - s_xx, rotated_yy - s_yy, rotated_xy - s_xy};  // eq. (34)
}

}  // namespace tessera
