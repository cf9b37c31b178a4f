#pragma once
// The von Mises yield condition and Wilkins' radial return (paper eqs 16 and 44; docs/method.md,
// "Strength"). Two forms of the condition, chosen per material:
//   paper:                  s_x^2 + s_y^2 + 2 s_xy^2 <= (2/3) Y^2, eq. (16) as printed;
//   plane_strain_von_mises: s_x^2 + s_y^2 + s_z^2 + 2 s_xy^2 <= (2/3) Y^2, s_z = -(s_x + s_y),
// the full von Mises condition of a plane-strain deviator (docs/method.md).

namespace tessera {

enum class YieldCriterion { paper, plane_strain_von_mises };

// The left-hand side of the condition: |s|^2 in the criterion's norm.
double deviator_norm_squared(YieldCriterion criterion, double s_xx, double s_yy, double s_xy);

// The von Mises equivalent stress of a plane-strain deviator, sqrt(3/2 s:s) with
// s_zz = -(s_xx + s_yy): the uniaxial stress with the same distortion energy.
double von_mises_stress(double s_xx, double s_yy, double s_xy);

// Scales (s_xx, s_yy, s_xy) onto the yield surface when outside it (eq. 44). Returns the
// increment of equivalent plastic strain, (sqrt(3/2)|s_trial| - Y) / (3 G), 0 when elastic.
double radial_return(YieldCriterion criterion, double yield_stress, double shear_modulus,
                     double& s_xx, double& s_yy, double& s_xy);

}  // namespace tessera
