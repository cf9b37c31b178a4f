#include "tessera/material/tensile_failure.hpp"

#include <algorithm>
#include <cmath>

namespace tessera {

double TensileFailure::largest_principal_stress(double pressure, double s_xx, double s_yy,
                                                double s_xy) {
  const double centre = 0.5 * (s_xx + s_yy);
  const double radius = std::hypot(0.5 * (s_xx - s_yy), s_xy);  // Mohr's circle in the plane
  const double s_zz = -(s_xx + s_yy);
  return -pressure + std::max(centre + radius, s_zz);
}

bool TensileFailure::fails(double pressure, double s_xx, double s_yy, double s_xy) const {
  if (-pressure > spall_strength) return true;
  return principal_stress_limit < std::numeric_limits<double>::infinity() &&
         largest_principal_stress(pressure, s_xx, s_yy, s_xy) > principal_stress_limit;
}

}  // namespace tessera
