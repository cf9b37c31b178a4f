// Equations of state: sound speed against finite differences of p(rho, e) via eq. (20),
// internal_energy_from_pressure round trips, the tension limit, and reference-state values
// of the paper's materials (Table I aluminium, section 4.2.1 beryllium); the Mie-Grueneisen
// EOS on the Rankine-Hugoniot states of its linear U_s - u_p reference.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "tessera/eos/ideal_gas.hpp"
#include "tessera/eos/mie_gruneisen.hpp"
#include "tessera/eos/osborne.hpp"
#include "tessera/eos/stiffened_gas.hpp"

namespace tessera {
namespace {

constexpr double kNoTensionLimit = -std::numeric_limits<double>::infinity();

// Beryllium, section 4.2.1, in the paper's g-cm-us units (Mbar).
constexpr OsborneParameters kBeryllium{.a1 = 0.951168,
                                       .a2 = 0.345301,
                                       .a2_star = -0.345301,
                                       .b0 = 0.926914,
                                       .b1 = 2.948420,
                                       .b2 = 0.507979,
                                       .c0 = 0.564362,
                                       .c1 = 0.620422,
                                       .e0 = 0.800000,
                                       .rho0 = 1.845,
                                       .p_min = -0.10};
constexpr double kBerylliumDensity = 1845.0;       // kg/m^3
constexpr double kBerylliumHugoniotSlope = 1.124;  // Table I

// Aluminium, Table I.
constexpr double kAluminiumDensity = 2785.0, kAluminiumSoundSpeed = 5328.0;
StiffenedGas aluminium(double min_pressure = kNoTensionLimit) {
  return StiffenedGas(kAluminiumDensity, kAluminiumSoundSpeed, 2.0, 1.338, min_pressure);
}

Osborne beryllium() { return Osborne(kBeryllium, kBerylliumHugoniotSlope); }

struct State {
  double density, internal_energy;
};

// Compression and tension, eta = rho/rho0 - 1 from -0.1 to +0.3, cold to hot [J/kg].
std::vector<State> solid_states(double reference_density) {
  std::vector<State> states;
  for (double eta : {-0.1, -0.05, -0.02, 0.0, 0.02, 0.05, 0.1, 0.2, 0.3})
    for (double e : {0.0, 1e4, 1e5, 1e6, 1e7, 1e8})
      states.push_back({reference_density * (1.0 + eta), e});
  return states;
}

// Central differences with relative step h = 1e-6 (in e, relative to the energy scale c0^2):
// truncation O(h^2) ~ 1e-12 and rounding ~ eps/h ~ 1e-10 of c^2, except where Osborne's
// a_bar switches at eta = 0 (p is C1, not C2, there): an O(h) error a2 h / a1 ~ 4e-7.
constexpr double kStep = 1e-6;
constexpr double kSoundSpeedTolerance = 1e-6;  // relative

// Checks eq. (20) at the state unless its stencil touches the tension limit; returns whether
// it checked.
bool check_sound_speed_against_finite_differences(const EquationOfState& eos, const State& s,
                                                  double energy_scale) {
  const double rho = s.density, e = s.internal_energy;
  const double drho = kStep * rho, de = kStep * energy_scale;
  const double p = eos.pressure(rho, e);
  const double p_denser = eos.pressure(rho + drho, e), p_lighter = eos.pressure(rho - drho, e);
  const double p_hotter = eos.pressure(rho, e + de), p_colder = eos.pressure(rho, e - de);
  const double limit = eos.min_pressure();
  for (double stencil_p : {p, p_denser, p_lighter, p_hotter, p_colder})
    if (stencil_p == limit) return false;  // the clamp is active: see *TensionLimit*
  const double dp_drho = (p_denser - p_lighter) / (2.0 * drho);
  const double dp_de = (p_hotter - p_colder) / (2.0 * de);
  const double expected = dp_drho + p / (rho * rho) * dp_de;  // eq. (20)
  EXPECT_NEAR(eos.sound_speed_squared(rho, e), expected, kSoundSpeedTolerance * expected)
      << eos.name() << " at rho = " << rho << ", e = " << e;
  return true;
}

// Checks e -> p -> e unless p is clamped (then many energies give the same pressure).
void check_round_trip(const EquationOfState& eos, const State& s, double tolerance) {
  const double p = eos.pressure(s.density, s.internal_energy);
  if (p == eos.min_pressure()) return;
  EXPECT_NEAR(eos.internal_energy_from_pressure(s.density, p), s.internal_energy, tolerance)
      << eos.name() << " at rho = " << s.density << ", e = " << s.internal_energy;
}

// ---- ideal gas ----

std::vector<State> gas_states() {
  std::vector<State> states;
  for (double rho : {0.01, 0.125, 1.0, 10.0, 1000.0})
    for (double e : {1.0, 2.5, 1e3, 1e6}) states.push_back({rho, e});
  return states;
}

TEST(EosIdealGas, SoundSpeedMatchesFiniteDifferences) {
  const IdealGas gas(1.4);
  for (const State& s : gas_states())  // energy step relative to each state's own e
    EXPECT_TRUE(check_sound_speed_against_finite_differences(gas, s, s.internal_energy));
}

TEST(EosIdealGas, InternalEnergyFromPressureRoundTrips) {
  const IdealGas gas(1.4);
  for (const State& s : gas_states()) check_round_trip(gas, s, 1e-14 * s.internal_energy);
}

// ---- stiffened gas (aluminium, Table I) ----

TEST(EosStiffenedGas, ReferenceStateHasZeroPressureAndBulkSoundSpeed) {
  const StiffenedGas al = aluminium();
  EXPECT_EQ(al.pressure(kAluminiumDensity, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(std::sqrt(al.sound_speed_squared(kAluminiumDensity, 0.0)), kAluminiumSoundSpeed);
}

TEST(EosStiffenedGas, SoundSpeedMatchesFiniteDifferences) {
  const StiffenedGas al = aluminium();  // no tension limit: every state is checked
  for (const State& s : solid_states(kAluminiumDensity))
    EXPECT_TRUE(check_sound_speed_against_finite_differences(
        al, s, kAluminiumSoundSpeed * kAluminiumSoundSpeed));
}

TEST(EosStiffenedGas, InternalEnergyFromPressureRoundTrips) {
  const double c0_squared = kAluminiumSoundSpeed * kAluminiumSoundSpeed;
  for (const State& s : solid_states(kAluminiumDensity))
    check_round_trip(aluminium(), s, 1e-10 * (s.internal_energy + c0_squared));
}

TEST(EosStiffenedGas, TensionLimitClampsPressure) {
  const StiffenedGas al = aluminium(-1e9);
  // eta = -0.05, cold: c0^2 (rho - rho0) = -3.95 GPa, clamped at -1 GPa.
  EXPECT_EQ(al.pressure(0.95 * kAluminiumDensity, 0.0), -1e9);
  for (const State& s : solid_states(kAluminiumDensity))
    EXPECT_GE(al.pressure(s.density, s.internal_energy), -1e9);
}

// ---- Osborne (beryllium, section 4.2.1) ----

TEST(EosOsborne, BerylliumReferenceSoundSpeedIs8030MetresPerSecond) {
  // c0^2 = a1 / (rho0 e0) in (cm/us)^2; 1 cm/us = 10 km/s.
  const double c0_cm_per_us = std::sqrt(kBeryllium.a1 / (kBeryllium.rho0 * kBeryllium.e0));
  EXPECT_NEAR(10.0 * c0_cm_per_us, 8.03, 0.005 * 8.03);  // km/s

  const Osborne be = beryllium();
  const double c0 = 1e4 * c0_cm_per_us;  // m/s
  EXPECT_NEAR(std::sqrt(be.sound_speed_squared(kBerylliumDensity, 0.0)), c0, 1e-12 * c0);
  EXPECT_NEAR(be.reference_sound_speed(), c0, 1e-12 * c0);
  EXPECT_EQ(be.pressure(kBerylliumDensity, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(be.reference_density(), kBerylliumDensity);
  EXPECT_DOUBLE_EQ(be.default_hugoniot_slope(), kBerylliumHugoniotSlope);
}

// Eq. (18) written out with beryllium's numbers, in Mbar at (eta, E' [Mbar]).
TEST(EosOsborne, PressureAtHandComputedPoints) {
  struct Point {
    double eta, energy_density_mbar, pressure_mbar;
  };
  const Point points[] = {
      {0.1, 0.01,
       (0.951168 * 0.1 + 0.345301 * 0.1 * 0.1 +
        0.01 * (0.926914 + 2.948420 * 0.1 + 0.507979 * 0.1 * 0.1) +
        0.01 * 0.01 * (0.564362 + 0.620422 * 0.1)) /
           (0.01 + 0.8)},
      {0.3, 0.1,
       (0.951168 * 0.3 + 0.345301 * 0.3 * 0.3 +
        0.1 * (0.926914 + 2.948420 * 0.3 + 0.507979 * 0.3 * 0.3) +
        0.1 * 0.1 * (0.564362 + 0.620422 * 0.3)) /
           (0.1 + 0.8)},
      {0.0, 0.05, (0.05 * 0.926914 + 0.05 * 0.05 * 0.564362) / (0.05 + 0.8)},
      // tension: a2* = -0.345301
      {-0.05, 0.0, (0.951168 * -0.05 - 0.345301 * 0.05 * 0.05) / 0.8},
      {-0.05, 0.02,
       (0.951168 * -0.05 - 0.345301 * 0.05 * 0.05 +
        0.02 * (0.926914 - 2.948420 * 0.05 + 0.507979 * 0.05 * 0.05) +
        0.02 * 0.02 * (0.564362 - 0.620422 * 0.05)) /
           (0.02 + 0.8)},
  };
  const Osborne be = beryllium();
  for (const Point& point : points) {
    const double density = 1845.0 * (1.0 + point.eta);                         // kg/m^3
    const double internal_energy = point.energy_density_mbar * 1e11 / 1845.0;  // e = E'/rho0
    const double expected = point.pressure_mbar * 1e11;                        // Pa
    EXPECT_NEAR(be.pressure(density, internal_energy), expected, 1e-12 * std::abs(expected))
        << "eta = " << point.eta << ", E' = " << point.energy_density_mbar << " Mbar";
  }
}

TEST(EosOsborne, SoundSpeedMatchesFiniteDifferences) {
  const Osborne be = beryllium();
  const auto states = solid_states(kBerylliumDensity);
  const double c0_squared = be.reference_sound_speed() * be.reference_sound_speed();
  int checked = 0;
  for (const State& s : states)
    checked += check_sound_speed_against_finite_differences(be, s, c0_squared) ? 1 : 0;
  // Skipped: the eta = -0.1 states with e <= 1e6 J/kg, where p_osb runs from -0.123 to
  // -0.106 Mbar, below p_min = -0.1 Mbar.
  EXPECT_EQ(checked, static_cast<int>(states.size()) - 4);
}

TEST(EosOsborne, InternalEnergyFromPressureRoundTrips) {
  const Osborne be = beryllium();
  const double c0_squared = be.reference_sound_speed() * be.reference_sound_speed();
  // e up to 1e8 J/kg (E' = 1.8 Mbar) reaches p > b0 + b1 eta + b2 eta^2, the other form of
  // the root.
  for (const State& s : solid_states(kBerylliumDensity))
    check_round_trip(be, s, 1e-10 * (s.internal_energy + c0_squared));
  EXPECT_EQ(be.internal_energy_from_pressure(kBerylliumDensity, 0.0), 0.0);
}

TEST(EosOsborne, TensionLimitClampsPressureButNotSoundSpeed) {
  const Osborne be = beryllium();
  const double p_min = -0.10 * 1e11;
  EXPECT_DOUBLE_EQ(be.min_pressure(), p_min);
  // Cold, eta = -0.1 and -0.2: p_osb = -0.123 and -0.255 Mbar.
  for (double eta : {-0.1, -0.2}) {
    const double density = kBerylliumDensity * (1.0 + eta);
    EXPECT_EQ(be.pressure(density, 0.0), p_min);
    // c^2 from eqs. (20), (22), (23) on the unclamped p_osb: about 0.9 c0^2, not the floor.
    const double c0_squared = be.reference_sound_speed() * be.reference_sound_speed();
    EXPECT_GT(be.sound_speed_squared(density, 0.0), 0.8 * c0_squared);
    EXPECT_LT(be.sound_speed_squared(density, 0.0), 1.2 * c0_squared);
  }
  for (const State& s : solid_states(kBerylliumDensity))
    EXPECT_GE(be.pressure(s.density, s.internal_energy), p_min);
  for (double eta = -0.5; eta <= 0.3; eta += 0.01)
    EXPECT_GE(be.pressure(kBerylliumDensity * (1.0 + eta), 1e4), p_min);
}

// ---- Mie-Grueneisen (aluminium: Table I's rho0, c0, s and Gamma0 = 2.0) ----

MieGruneisen aluminium_mie_gruneisen(double min_pressure = kNoTensionLimit) {
  return MieGruneisen(kAluminiumDensity, kAluminiumSoundSpeed, 1.338, 2.0, min_pressure);
}

TEST(EosMieGruneisen, ReferenceStateHasZeroPressureAndBulkSoundSpeed) {
  const MieGruneisen al = aluminium_mie_gruneisen();
  EXPECT_EQ(al.pressure(kAluminiumDensity, 0.0), 0.0);
  EXPECT_NEAR(std::sqrt(al.sound_speed_squared(kAluminiumDensity, 0.0)), kAluminiumSoundSpeed, 1e-9);
  EXPECT_EQ(al.default_hugoniot_slope(), 1.338);
}

// A shock into material at rest with particle velocity u_p runs at U_s = c0 + s u_p; the
// jump conditions give rho = rho0 U_s / (U_s - u_p), p = rho0 U_s u_p and e = u_p^2 / 2: on
// the reference curve itself, so the EOS must return p exactly (to round-off).
TEST(EosMieGruneisen, ShockStatesLieOnTheLinearHugoniot) {
  const MieGruneisen al = aluminium_mie_gruneisen();
  for (double u_p : {10.0, 100.0, 500.0, 1000.0, 2000.0, 4000.0}) {
    const double u_s = kAluminiumSoundSpeed + 1.338 * u_p;
    const double rho = kAluminiumDensity * u_s / (u_s - u_p);
    const double p = kAluminiumDensity * u_s * u_p;
    EXPECT_NEAR(al.pressure(rho, 0.5 * u_p * u_p), p, 1e-12 * p) << "u_p = " << u_p;
    EXPECT_NEAR(al.internal_energy_from_pressure(rho, p), 0.5 * u_p * u_p, 1e-9 * u_p * u_p);
  }
  // By hand at u_p = 2 km/s: U_s = 8004 m/s, p = 2785 x 8004 x 2000 = 44.58 GPa at 1.333 rho0.
  const double u_s = kAluminiumSoundSpeed + 1.338 * 2000.0;
  EXPECT_NEAR(al.pressure(kAluminiumDensity * u_s / (u_s - 2000.0), 2e6), 44.58e9, 1e-3 * 44.58e9);
}

// Off the Hugoniot, p - p_H = Gamma0 rho0 (e - e_H): a hotter state at the same density.
TEST(EosMieGruneisen, HeatAddsGamma0Rho0PerUnitEnergy) {
  const MieGruneisen al = aluminium_mie_gruneisen();
  for (double rho : {0.9 * kAluminiumDensity, kAluminiumDensity, 1.2 * kAluminiumDensity}) {
    const double gained = al.pressure(rho, 2e5) - al.pressure(rho, 1e5);
    EXPECT_NEAR(gained, 2.0 * kAluminiumDensity * 1e5, 1e-9 * gained);
  }
}

TEST(EosMieGruneisen, SoundSpeedMatchesFiniteDifferences) {
  const MieGruneisen al = aluminium_mie_gruneisen();
  int checked = 0;
  for (const State& s : solid_states(kAluminiumDensity))
    checked += check_sound_speed_against_finite_differences(al, s, kAluminiumSoundSpeed * kAluminiumSoundSpeed);
  EXPECT_GT(checked, 45);
}

TEST(EosMieGruneisen, InternalEnergyFromPressureRoundTrips) {
  const MieGruneisen al = aluminium_mie_gruneisen();
  for (const State& s : solid_states(kAluminiumDensity)) check_round_trip(al, s, 1e-6 * (1.0 + s.internal_energy));
}

// Far beyond the linear Hugoniot's range (eta s > 0.95, rho > 3.5 rho0 here) the reference
// continues along its tangent: the Hugoniot pressure keeps rising, and pressure and sound
// speed stay finite at any energy, never a crash.
TEST(EosMieGruneisen, ExtremeCompressionStaysFinite) {
  const MieGruneisen al = aluminium_mie_gruneisen();
  double last = 0.0;
  for (double ratio = 3.0; ratio <= 10.0; ratio += 0.5) {
    const double rho = ratio * kAluminiumDensity;
    const MieGruneisen::Reference ref = al.reference(rho);
    EXPECT_GT(ref.pressure, last);
    EXPECT_NEAR(al.pressure(rho, ref.energy), ref.pressure, 1e-12 * ref.pressure);
    last = ref.pressure;
    for (double e : {0.0, ref.energy, 10.0 * ref.energy}) {
      EXPECT_TRUE(std::isfinite(al.pressure(rho, e)));
      EXPECT_TRUE(std::isfinite(al.sound_speed_squared(rho, e)));
      EXPECT_GT(al.sound_speed_squared(rho, e), 0.0);
    }
  }
}

TEST(EosMieGruneisen, TensionLimitClampsPressure) {
  const MieGruneisen al = aluminium_mie_gruneisen(-1e9);
  EXPECT_EQ(al.pressure(0.8 * kAluminiumDensity, 0.0), -1e9);
  EXPECT_GT(al.sound_speed_squared(0.8 * kAluminiumDensity, 0.0), 0.0);
}

}  // namespace
}  // namespace tessera
