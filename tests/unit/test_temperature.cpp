// Temperature (material/temperature.hpp): T = T_room + (e - e_s(rho)) / c_v with e_s the
// isentrope through the reference state. Against a closed form: the paper's aluminium on the
// stiffened gas (gamma0 = 2, so p = c0^2 (rho - rho0) + rho e) has the isentrope
// e_s = c0^2 (rho - rho0)^2 / (2 rho rho0) (integrating factor 1/rho in de/drho = p / rho^2).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "tessera/eos/ideal_gas.hpp"
#include "tessera/eos/mie_gruneisen.hpp"
#include "tessera/eos/stiffened_gas.hpp"
#include "tessera/material/temperature.hpp"

namespace tessera {
namespace {

constexpr double kRho0 = 2785.0, kC0 = 5328.0, kCv = 900.0, kRoom = 293.15;

TEST(Temperature, TheStiffenedGasIsentropeMatchesItsClosedForm) {
  const StiffenedGas al(kRho0, kC0, 2.0, 1.338, -std::numeric_limits<double>::infinity());
  const TemperatureModel model(al, kCv, kRoom);
  for (double ratio : {0.55, 0.8, 0.97, 1.0, 1.03, 1.2, 1.6, 2.5, 3.9}) {
    const double rho = ratio * kRho0;
    const double exact = kC0 * kC0 * (rho - kRho0) * (rho - kRho0) / (2.0 * rho * kRho0);
    // RK4 and cubic Hermite between table points 0.17 % apart in density: fourth order.
    EXPECT_NEAR(model.isentrope_energy(rho), exact, 1e-8 * exact + 1e-6) << "rho/rho0 = " << ratio;
    EXPECT_NEAR(model.temperature(rho, exact), kRoom, 1e-8 * exact / kCv + 1e-9);
  }
  // Heat at fixed density raises T by e / c_v.
  EXPECT_NEAR(model.temperature(1.1 * kRho0, model.isentrope_energy(1.1 * kRho0) + 9e4), kRoom + 100.0, 1e-9);
}

TEST(Temperature, AnIdealGasIsAllThermal) {
  const IdealGas air(1.4);
  const TemperatureModel model(air, 718.0, kRoom);
  EXPECT_DOUBLE_EQ(model.temperature(1.2, 718.0 * 300.0), 300.0);
}

// A shock heats: on the Mie-Grueneisen Hugoniot the energy exceeds the isentrope's, the more
// the stronger the shock (the entropy jump grows as the cube of the compression at first).
TEST(Temperature, AShockHeatsTheMaterial) {
  const MieGruneisen al(kRho0, kC0, 1.338, 2.0, -std::numeric_limits<double>::infinity());
  const TemperatureModel model(al, kCv, kRoom);
  double last_rise = 0.0;
  for (double u_p : {100.0, 500.0, 1000.0, 2000.0}) {
    const double u_s = kC0 + 1.338 * u_p, rho = kRho0 * u_s / (u_s - u_p);
    const double rise = model.temperature(rho, 0.5 * u_p * u_p) - kRoom;
    EXPECT_GT(rise, last_rise) << "u_p = " << u_p;
    last_rise = rise;
  }
  EXPECT_GT(last_rise, 100.0);  // 2 km/s: several hundred kelvin
  EXPECT_LT(last_rise, 2000.0);
}

}  // namespace
}  // namespace tessera
