// Strength building blocks: radial return (eq. 44), the rotation correction (eqs 33-35), and
// objectivity of the deviatoric stress update under rigid rotation (section 3.4).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "tessera/eos/stiffened_gas.hpp"
#include "tessera/material/tensile_failure.hpp"
#include "tessera/mesh/voronoi_builder.hpp"
#include "tessera/solver/cell_coupling.hpp"
#include "tessera/solver/deviatoric_operator.hpp"
#include "tessera/strength/johnson_cook.hpp"
#include "tessera/strength/steinberg_guinan.hpp"
#include "tessera/strength/stress_rotation.hpp"
#include "tessera/strength/yield_criterion.hpp"

namespace tessera {
namespace {

constexpr double kYield = 3.0e8;
constexpr double kShear = 2.76e10;

class RadialReturn : public ::testing::TestWithParam<YieldCriterion> {};

TEST_P(RadialReturn, ReturnedStressLiesOnTheYieldSurfaceAndKeepsItsDirection) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> s(-1e9, 1e9);
  for (int k = 0; k < 200; ++k) {
    const double xx = s(rng), yy = s(rng), xy = s(rng);
    double a = xx, b = yy, c = xy;
    const double norm = std::sqrt(deviator_norm_squared(GetParam(), xx, yy, xy));
    const double radius = std::sqrt(2.0 / 3.0) * kYield;
    const double plastic = radial_return(GetParam(), kYield, kShear, a, b, c);
    if (norm <= radius) {
      EXPECT_EQ(plastic, 0.0);
      EXPECT_EQ(a, xx);  // elastic states untouched
      continue;
    }
    EXPECT_NEAR(std::sqrt(deviator_norm_squared(GetParam(), a, b, c)), radius, 1e-9 * radius);
    const double scale = a / xx;  // same direction: every component scaled alike
    EXPECT_NEAR(b, scale * yy, 1e-6);
    EXPECT_NEAR(c, scale * xy, 1e-6);
    EXPECT_GT(scale, 0.0);
    // Equivalent plastic strain: the excess of the equivalent stress over Y, over 3G.
    EXPECT_NEAR(plastic, std::sqrt(1.5) * (norm - radius) / (3.0 * kShear), 1e-15);
  }
}

INSTANTIATE_TEST_SUITE_P(BothCriteria, RadialReturn,
                         ::testing::Values(YieldCriterion::paper, YieldCriterion::plane_strain_von_mises),
                         [](const auto& info) {
                           return info.param == YieldCriterion::paper ? "paper" : "plane_strain_von_mises";
                         });

TEST(YieldCriterion, UniaxialStrainLimitsDifferBySqrtSixFifths) {
  // Uniaxial strain: s_x = -2 s_y = -2 s_z (docs/method.md, "Reference solutions for the
  // tests"). At yield s_x = 2Y/3 with the full von Mises condition, and sqrt(6/5) times that
  // with the paper's eq. (16).
  auto s_x_at_yield = [](YieldCriterion c) {
    double a = 2.0e9, b = -1.0e9, xy = 0.0;
    radial_return(c, kYield, kShear, a, b, xy);
    return a;
  };
  EXPECT_NEAR(s_x_at_yield(YieldCriterion::plane_strain_von_mises), 2.0 * kYield / 3.0, 1e-6);
  EXPECT_NEAR(s_x_at_yield(YieldCriterion::paper), std::sqrt(1.2) * 2.0 * kYield / 3.0, 1e-6);
}

TEST(RotationCorrection, IsTheTensorRotationOfEq33) {
  const double sxx = 3.0, syy = -1.0, sxy = 0.7, w = 0.3;
  const StressIncrement d = rotation_correction(sxx, syy, sxy, std::sin(w));
  // R s R^T with R the counter-clockwise rotation by w.
  const double c = std::cos(w), s = std::sin(w);
  const double r[2][2] = {{c, -s}, {s, c}};
  const double t[2][2] = {{sxx, sxy}, {sxy, syy}};
  double rotated[2][2] = {};
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
      for (int k = 0; k < 2; ++k)
        for (int l = 0; l < 2; ++l) rotated[i][j] += r[i][k] * t[k][l] * r[j][l];
  EXPECT_NEAR(sxx + d.xx, rotated[0][0], 1e-14);
  EXPECT_NEAR(syy + d.yy, rotated[1][1], 1e-14);
  EXPECT_NEAR(sxy + d.xy, rotated[0][1], 1e-14);
  // Invariant: the trace and the J2-like norm are unchanged.
  const double before = sxx * sxx + syy * syy + 2 * sxy * sxy;
  const double after = rotated[0][0] * rotated[0][0] + rotated[1][1] * rotated[1][1] +
                       2 * rotated[0][1] * rotated[0][1];
  EXPECT_NEAR(before, after, 1e-13);
}

TEST(DeviatoricOperator, StressOfARigidlyRotatingBlockRotatesAsATensor) {
  // A pre-stressed elastic block turned a quarter turn by a prescribed rigid rotation
  // u = -W (y - yc), v = W (x - xc): the strain rates vanish (least squares is exact for this
  // linear field away from the walls) and the stress must rotate with the material, so after a
  // quarter turn s_xx and s_yy swap, s_xy changes sign, and J2 is unchanged. The particles are
  // made so heavy that the strength flux cannot disturb the prescribed velocities: the cells
  // next to the walls, whose mirrored neighbours do not rotate rigidly, then cannot spoil the
  // interior.
  const Domain box{0.0, 1.0, 0.0, 1.0};
  Particles p;
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> shake(-0.2, 0.2);
  const int n_side = 20;
  const double h = 1.0 / n_side;
  for (int j = 0; j < n_side; ++j)
    for (int i = 0; i < n_side; ++i)
      p.add((i + 0.5 + shake(rng)) * h, (j + 0.5 + shake(rng)) * h, 0, 0, 1e30, 2785, 0, 0, false);
  const double s0[3] = {2.0e8, -0.5e8, 0.8e8};
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.deviatoric_xx[i] = s0[0];
    p.deviatoric_yy[i] = s0[1];
    p.deviatoric_xy[i] = s0[2];
  }
  Material aluminium;
  aluminium.name = "aluminium";
  aluminium.eos = std::make_shared<StiffenedGas>(2785, 5328, 2.0, 1.338, -1e300);
  aluminium.strength = std::make_shared<ElasticPerfectlyPlastic>(kShear, 1e12);  // stays elastic
  const MaterialTable materials{aluminium};
  Mesh mesh;
  PointPositions points;
  build_voronoi_mesh(p, box, mesh, points);
  CellCoupling coupling;
  coupling.prepare(mesh, points, p, false, true);
  const double spin = 1.0e4, steps = 400, dt = 0.5 * M_PI / spin / steps;
  std::vector<double> face_velocity(mesh.n_faces());
  const std::vector<std::uint8_t> no_parting(mesh.n_faces(), 0);
  auto impose_rotation = [&] {
    for (std::size_t i = 0; i < p.size(); ++i) {
      p.u[i] = -spin * (p.y[i] - 0.5);
      p.v[i] = spin * (p.x[i] - 0.5);
    }
    for (std::size_t f = 0; f < mesh.n_faces(); ++f)
      face_velocity[f] = -spin * (mesh.face_mid_y[f] - 0.5) * mesh.face_normal_x[f] +
                         spin * (mesh.face_mid_x[f] - 0.5) * mesh.face_normal_y[f];
  };
  DeviatoricOperator deviatoric;
  const double j2 = s0[0] * s0[0] + s0[1] * s0[1] + 2 * s0[2] * s0[2];
  // After turning through angle w, the stress is R(w) s0 R(w)^T (counter-clockwise).
  auto check_turned = [&](double w) {
    const double c = std::cos(w), sn = std::sin(w);
    const double xx = c * c * s0[0] + sn * sn * s0[1] - 2 * sn * c * s0[2];
    const double yy = sn * sn * s0[0] + c * c * s0[1] + 2 * sn * c * s0[2];
    const double xy = sn * c * (s0[0] - s0[1]) + (c * c - sn * sn) * s0[2];
    int interior = 0;
    for (std::size_t cell = 0; cell < p.size(); ++cell) {
      bool near_wall = false;
      for (int k = mesh.cell_face_offset[cell]; k < mesh.cell_face_offset[cell + 1]; ++k)
        near_wall = near_wall || mesh.is_wall_face(mesh.cell_faces[k]);
      if (near_wall) continue;  // the mirrored velocity field is not a rigid rotation there
      ++interior;
      const double sxx = p.deviatoric_xx[cell], syy = p.deviatoric_yy[cell], sxy = p.deviatoric_xy[cell];
      EXPECT_NEAR(sxx * sxx + syy * syy + 2 * sxy * sxy, j2, 1e-4 * j2);
      EXPECT_NEAR(sxx, xx, 1e-4 * s0[0]);
      EXPECT_NEAR(syy, yy, 1e-4 * s0[0]);
      EXPECT_NEAR(sxy, xy, 1e-4 * s0[0]);
    }
    return interior;
  };
  for (int half = 1; half <= 2; ++half) {
    for (int s = 0; s < steps / 2; ++s) {
      impose_rotation();
      deviatoric.apply(dt, mesh, points, coupling, PlanarCoordinates(), materials, face_velocity, no_parting, p);
    }
    EXPECT_GT(check_turned(0.25 * M_PI * half), 250);  // an eighth, then a quarter turn
  }
}

// Johnson-Cook, Y = (A + B eps^n)(1 + C ln(epsdot*))(1 - T*^m), by hand with OFHC copper's
// constants of Johnson & Cook (1983): A = 90 MPa, B = 292 MPa, n = 0.31, C = 0.025, m = 1.09,
// T_room 294 K, T_melt 1356 K.
TEST(JohnsonCookModel, FlowStressFollowsTheThreeFactors) {
  JohnsonCookParameters p;
  p.shear_modulus = 4.6e10;
  p.yield_stress = 9.0e7;
  p.hardening_modulus = 2.92e8;
  p.hardening_exponent = 0.31;
  p.strain_rate_coefficient = 0.025;
  p.reference_strain_rate = 1.0;
  p.thermal_softening = true;
  p.thermal_softening_exponent = 1.09;
  p.room_temperature = 294.0;
  p.melt_temperature = 1356.0;
  const JohnsonCook copper(p);
  auto y = [&](double eps, double rate, double t) {
    return copper.yield_stress({8960.0, 0.0, 0.0, eps, rate, t});
  };
  EXPECT_DOUBLE_EQ(y(0.0, 0.0, 294.0), 9.0e7);                       // A, quasi-static, cold
  EXPECT_NEAR(y(0.5, 0.5, 294.0), 9.0e7 + 2.92e8 * std::pow(0.5, 0.31), 1.0);  // rates below epsdot_0 do not soften
  EXPECT_NEAR(y(0.0, 1e4, 294.0), 9.0e7 * (1.0 + 0.025 * std::log(1e4)), 1.0);
  const double t_star = (800.0 - 294.0) / (1356.0 - 294.0);
  EXPECT_NEAR(y(0.0, 0.0, 800.0), 9.0e7 * (1.0 - std::pow(t_star, 1.09)), 1.0);
  EXPECT_EQ(y(0.2, 1e3, 1400.0), 0.0);                               // molten
  EXPECT_DOUBLE_EQ(y(0.0, 0.0, std::numeric_limits<double>::quiet_NaN()), 9.0e7);  // no temperature
  EXPECT_EQ(copper.shear_modulus({}), 4.6e10);
}

// Spall (material/tensile_failure.hpp): the mean stress of sigma = -p I + s is -p; the largest
// principal stress is the larger of the in-plane one from Mohr's circle and s_zz - p.
TEST(TensileFailure, FailsOnTheMeanStressBeyondTheSpallStrength) {
  TensileFailure failure;
  failure.spall_strength = 1.0e9;
  EXPECT_FALSE(failure.fails(-0.99e9, 0.0, 0.0, 0.0));
  EXPECT_TRUE(failure.fails(-1.01e9, 0.0, 0.0, 0.0));
  // A deviator does not change the mean stress.
  EXPECT_FALSE(failure.fails(-0.99e9, 3e8, -1e8, 2e8));
  EXPECT_FALSE(failure.fails(5e9, 0.0, 0.0, 0.0));  // compression never fails it
}

TEST(TensileFailure, LargestPrincipalStressIncludesTheOutOfPlaneComponent) {
  // In plane: s = [[1, 2], [2, -3]] 1e8, centre -1e8, radius sqrt(4 + 4) 1e8: 1.828e8;
  // s_zz = 2e8 is larger.
  EXPECT_NEAR(TensileFailure::largest_principal_stress(0.0, 1e8, -3e8, 2e8), 2e8, 1e-3);
  // s = [[3, 0], [0, 1]] 1e8: in plane 3e8 beats s_zz = -4e8; p = 1e8 shifts it.
  EXPECT_NEAR(TensileFailure::largest_principal_stress(1e8, 3e8, 1e8, 0.0), 2e8, 1e-3);
  EXPECT_NEAR(TensileFailure::largest_principal_stress(0.0, 1e8, -3e8, 0.0), 2e8, 1e-3);
  EXPECT_NEAR(TensileFailure::largest_principal_stress(0.0, 1e8, -3e8, 2e8 * std::sqrt(3.0)),
              -1e8 + 4e8, 1e-3);  // radius 4e8 beats s_zz
  TensileFailure failure;
  failure.principal_stress_limit = 1.5e8;
  EXPECT_TRUE(failure.fails(0.0, 1e8, -3e8, 2e8));   // sigma_1 = 2e8: fails
  EXPECT_FALSE(failure.fails(1e8, 1e8, -3e8, 2e8));  // sigma_1 = 1e8 under pressure: holds
}


// Steinberg-Guinan (strength/steinberg_guinan.hpp), each term alone against its closed form, with
// OFHC copper's constants of Steinberg, Cochran & Guinan (1980).
SteinbergGuinanParameters copper_steinberg_guinan() {
  SteinbergGuinanParameters p;
  p.shear_modulus = 4.77e10;
  p.yield_stress = 1.2e8;
  p.max_yield_stress = 6.4e8;
  p.hardening_coefficient = 36.0;
  p.hardening_exponent = 0.45;
  p.pressure_coefficient = p.yield_pressure_coefficient = 2.83e-11;
  p.temperature_coefficient = -3.77e-4;
  p.reference_density = 8930.0;
  p.reference_temperature = 300.0;
  p.melts = true;
  p.melt_temperature = 1790.0;
  p.melt_exponent = 1.5;
  p.melt_gruneisen_gamma = 2.02;
  return p;
}

TEST(SteinbergGuinan, AtTheReferenceStateItIsG0AndY0) {
  const SteinbergGuinan model(copper_steinberg_guinan());
  const StrengthState reference{8930.0, 0.0, 0.0, 0.0, 0.0, 300.0};
  EXPECT_DOUBLE_EQ(model.shear_modulus(reference), 4.77e10);
  EXPECT_DOUBLE_EQ(model.yield_stress(reference), 1.2e8);
  EXPECT_DOUBLE_EQ(model.melt_temperature(8930.0), 1790.0);
}

TEST(SteinbergGuinan, WorkHardensToItsCap) {
  const SteinbergGuinan model(copper_steinberg_guinan());
  for (double eps : {0.01, 0.05, 0.2}) {
    const StrengthState s{8930.0, 0.0, 0.0, eps, 0.0, 300.0};
    EXPECT_NEAR(model.yield_stress(s), 1.2e8 * std::pow(1.0 + 36.0 * eps, 0.45), 1e-6);
    EXPECT_DOUBLE_EQ(model.shear_modulus(s), 4.77e10);  // G does not harden
  }
  // 1.2e8 (1 + 36 eps)^0.45 passes Y_max = 6.4e8 at eps = 1.1
  EXPECT_DOUBLE_EQ(model.yield_stress({8930.0, 0.0, 0.0, 2.0, 0.0, 300.0}), 6.4e8);
}

TEST(SteinbergGuinan, PressureStiffensAndStrengthensThroughEtaToTheMinusAThird) {
  const SteinbergGuinan model(copper_steinberg_guinan());
  const double rho = 1.2 * 8930.0, p = 30e9;
  const StrengthState s{rho, p, 0.0, 0.0, 0.0, 300.0};
  const double factor = 1.0 + 2.83e-11 * p / std::cbrt(1.2);
  EXPECT_NEAR(model.shear_modulus(s), 4.77e10 * factor, 1e-3);
  EXPECT_NEAR(model.yield_stress(s), 1.2e8 * factor, 1e-6);
}

TEST(SteinbergGuinan, HeatSoftensAndMeltingRemovesStrength) {
  const SteinbergGuinan model(copper_steinberg_guinan());
  const StrengthState hot{8930.0, 0.0, 0.0, 0.0, 0.0, 800.0};
  EXPECT_NEAR(model.shear_modulus(hot), 4.77e10 * (1.0 - 3.77e-4 * 500.0), 1e-3);
  EXPECT_NEAR(model.yield_stress(hot), 1.2e8 * (1.0 - 3.77e-4 * 500.0), 1e-6);
  // Lindemann: compressed by 10 %, T_m = 1790 exp(3 (1 - 1/1.1)) 1.1^(2 (2.02 - 1.5 - 1/3)).
  const double t_melt = 1790.0 * std::exp(3.0 * (1.0 - 1.0 / 1.1)) * std::pow(1.1, 2.0 * (2.02 - 1.5 - 1.0 / 3.0));
  EXPECT_NEAR(model.melt_temperature(1.1 * 8930.0), t_melt, 1e-9);
  EXPECT_GT(model.yield_stress({1.1 * 8930.0, 0.0, 0.0, 0.0, 0.0, t_melt - 1.0}), 0.0);
  EXPECT_EQ(model.yield_stress({1.1 * 8930.0, 0.0, 0.0, 0.0, 0.0, t_melt}), 0.0);
  EXPECT_EQ(model.shear_modulus({1.1 * 8930.0, 0.0, 0.0, 0.0, 0.0, t_melt}), 0.0);
  // Without a temperature the thermal term and melting are left out.
  const double none = std::numeric_limits<double>::quiet_NaN();
  EXPECT_DOUBLE_EQ(model.yield_stress({8930.0, 0.0, 0.0, 0.0, 0.0, none}), 1.2e8);
}

}  // namespace
}  // namespace tessera
