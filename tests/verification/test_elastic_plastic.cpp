// Elastic-plastic waves with known answers (section 3.4; docs/method.md, "Reference solutions for
// the tests"): the speeds of elastic longitudinal and shear waves, and the two-wave structure of a
// uniaxial-strain impact (elastic precursor at the Hugoniot elastic limit, plastic wave behind),
// for both yield criteria and with Johnson-Cook work hardening (the hardening piston); energy
// conservation with plastic work; first versus second order.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "tessera/diagnostics/totals.hpp"
#include "tessera/setup/deck.hpp"
#include "tessera/solver/simulation.hpp"

namespace tessera {
namespace {

// Table I aluminium (stiffened gas).
constexpr double kRho0 = 2785.0, kC0 = 5328.0, kShear = 2.76e10, kYield = 3.0e8;
const double kBulk = kRho0 * kC0 * kC0;
const double kLongitudinal = std::sqrt((kBulk + 4.0 * kShear / 3.0) / kRho0);  // c_L
const double kTransverse = std::sqrt(kShear / kRho0);                          // c_S

const std::string kDeck = std::string(TESSERA_SOURCE_DIR) + "/examples/elastic_plastic_impact.toml";

// Column averages of a particle quantity on the square lattice, keyed by column centre x.
template <class F>
std::map<long, double> column_means(const Particles& p, double spacing, F value) {
  std::map<long, std::pair<double, int>> sums;
  for (std::size_t i = 0; i < p.size(); ++i) {
    auto& s = sums[std::lround(p.x[i] / spacing - 0.5)];
    s.first += value(i);
    s.second += 1;
  }
  std::map<long, double> means;
  for (const auto& [k, s] : sums) means[k] = s.first / s.second;
  return means;
}

// The rightmost x at which the column profile crosses `level` coming from the right
// (linear interpolation between column centres).
double rightmost_crossing(const std::map<long, double>& profile, double spacing, double level) {
  for (auto it = profile.rbegin(); std::next(it) != profile.rend(); ++it) {
    const auto inner = std::next(it);
    if ((inner->second - level) * (it->second - level) <= 0.0 && inner->second != it->second) {
      const double f = (level - inner->second) / (it->second - inner->second);
      return ((inner->first + 0.5) + f * (it->first - inner->first)) * spacing;
    }
  }
  return -1.0;
}

double stress_xx(const Particles& p, std::size_t i) { return -p.pressure[i] + p.deviatoric_xx[i]; }

void run_to(Simulation& sim, double t) {
  while (sim.time() < t * (1 - 1e-12)) sim.step(t - sim.time());
}

constexpr double kSpacing = 1e-4;  // the example deck's lattice

// The elastic precursor's half-amplitude point at two times gives its speed in the
// laboratory; the wave speed is that relative to the material ahead of it, which moves at
// velocity_ahead (the plate's initial velocity).
double precursor_speed(Simulation& sim, double amplitude, double velocity_ahead, double t1, double t2) {
  auto front = [&] {
    return rightmost_crossing(column_means(sim.particles(), kSpacing,
                                           [&](std::size_t i) { return -stress_xx(sim.particles(), i); }),
                              kSpacing, 0.5 * amplitude);
  };
  run_to(sim, t1);
  const double x1 = front();
  run_to(sim, t2);
  return (front() - x1) / (t2 - t1) - velocity_ahead;
}

TEST(ElasticWaves, UniaxialStrainPulseTravelsAtTheLongitudinalSpeed) {
  // 5 m/s into the wall with a yield stress no wave reaches: a purely elastic step of
  // amplitude rho0 c_L u0 (acoustic impedance) that must travel at c_L within 1%.
  const Problem problem = load_deck(kDeck, {"region[0].velocity=[-5.0, 0.0]",
                                            "material[0].strength.yield_stress=1e12"});
  Simulation sim(problem.domain, problem.materials, problem.particles, problem.run);
  const double amplitude = kRho0 * kLongitudinal * 5.0;
  const double speed = precursor_speed(sim, amplitude, -5.0, 1.5e-6, 3.0e-6);
  RecordProperty("elastic_pulse_speed_m_s", std::to_string(speed));
  EXPECT_NEAR(speed, kLongitudinal, 0.01 * kLongitudinal) << "c_L = " << kLongitudinal;
}

TEST(ElasticWaves, PlaneShearWaveTravelsAtTheShearSpeed) {
  // A step in transverse velocity v across x = 10 mm splits into two shear waves at +-c_S; the
  // right-going one carries v from v0/2 to 0. The box is tall enough (30 mm) that nothing from
  // the top and bottom walls, where v must vanish, reaches mid-height by 2 us. The front is
  // timed between 1 and 2 us, once its shape has settled.
  const Problem base = load_deck(kDeck, {"material[0].strength.yield_stress=1e12"});
  const double h = 2e-4, v0 = 5.0;
  Particles p;
  for (int j = 0; j < 150; ++j)
    for (int i = 0; i < 100; ++i) {
      const double x = (i + 0.5) * h, y = (j + 0.5) * h;
      p.add(x, y, 0.0, x < 0.010 ? v0 : 0.0, kRho0 * h * h, kRho0, 0.0, 0, false);
    }
  RunControl run = base.run;
  Simulation sim(Domain{0.0, 0.020, 0.0, 0.030}, base.materials, p, run);
  auto front = [&] {
    const Particles& q = sim.particles();
    std::map<long, std::pair<double, int>> sums;  // columns of the middle rows only
    for (std::size_t i = 0; i < q.size(); ++i) {
      if (std::abs(q.y[i] - 0.015) > 0.001) continue;
      auto& s = sums[std::lround(q.x[i] / h - 0.5)];
      s.first += q.v[i];
      s.second += 1;
    }
    std::map<long, double> profile;
    for (const auto& [k, s] : sums) profile[k] = s.first / s.second;
    return rightmost_crossing(profile, h, 0.25 * v0);
  };
  run_to(sim, 1.0e-6);
  const double x1 = front();
  run_to(sim, 2.0e-6);
  const double speed = (front() - x1) / 1.0e-6;
  RecordProperty("shear_wave_speed_m_s", std::to_string(speed));
  EXPECT_NEAR(speed, kTransverse, 0.02 * kTransverse) << "c_S = " << kTransverse;
}

struct ImpactCase {
  const char* name;
  const char* criterion;
  double hel;  // analytic Hugoniot elastic limit [Pa] (docs/method.md)
  std::vector<std::string> strength;  // more [material.strength] overrides
};

class FlyerPlate : public ::testing::TestWithParam<ImpactCase> {};

TEST_P(FlyerPlate, PrecursorAtTheElasticLimitThenAPlasticWave) {
  const ImpactCase c = GetParam();
  std::vector<std::string> overrides = {std::string("material[0].strength.yield_criterion=\"") +
                                        c.criterion + "\""};
  overrides.insert(overrides.end(), c.strength.begin(), c.strength.end());
  const Problem problem = load_deck(kDeck, overrides);
  Simulation sim(problem.domain, problem.materials, problem.particles, problem.run);
  const Totals start = compute_totals(sim.particles());
  // Precursor speed from its half-amplitude point between 2.5 and 4 us.
  const double speed = precursor_speed(sim, c.hel, -200.0, 2.5e-6, 4.0e-6);
  RecordProperty("precursor_speed_m_s", std::to_string(speed));
  EXPECT_NEAR(speed, kLongitudinal, 0.03 * kLongitudinal);

  // The elastic plateau: columns between 1.0 and 2.5 mm behind the precursor's half point
  // (the plastic wave, 4.3 mm behind by now, has not reached them).
  const auto profile = column_means(sim.particles(), kSpacing,
                                    [&](std::size_t i) { return -stress_xx(sim.particles(), i); });
  const double front = rightmost_crossing(profile, kSpacing, 0.5 * c.hel);
  std::vector<double> plateau;
  for (const auto& [k, s] : profile) {
    const double x = (k + 0.5) * kSpacing;
    if (x > front - 2.5e-3 && x < front - 1.0e-3) plateau.push_back(s);
  }
  ASSERT_GE(plateau.size(), 12u);
  std::nth_element(plateau.begin(), plateau.begin() + plateau.size() / 2, plateau.end());
  const double hel = plateau[plateau.size() / 2];
  RecordProperty("hel_Pa", std::to_string(hel));
  RecordProperty("hel_analytic_Pa", std::to_string(c.hel));
  EXPECT_NEAR(hel, c.hel, 0.03 * c.hel) << c.criterion;

  // The plastic wave: near the wall the material has flowed and the stress is far above HEL.
  const Particles& p = sim.particles();
  double wall_stress = 0.0, wall_strain = 0.0, wall_flow_stress = 0.0;
  int n = 0;
  const StrengthModel& strength = *sim.materials()[0].strength;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.x[i] > 2e-3 && p.x[i] < 6e-3) {
      wall_stress += -stress_xx(p, i);
      wall_strain += p.plastic_strain[i];
      wall_flow_stress += strength.yield_stress({p.density[i], p.pressure[i], p.internal_energy[i],
                                                 p.plastic_strain[i]});
      ++n;
    }
  EXPECT_GT(wall_stress / n, 3.0 * c.hel);
  EXPECT_GT(wall_strain / n, 1e-3);
  // Behind the plastic wave a hardening solid flows at more than its initial yield stress.
  if (!c.strength.empty()) {
    EXPECT_GT(wall_flow_stress / n, 1.05 * kYield);
  }
  RecordProperty("flow_stress_behind_plastic_wave_Pa", std::to_string(wall_flow_stress / n));
  // Energy, with the plastic work in the internal energy, is conserved in the closed channel.
  const Totals end = compute_totals(p);
  EXPECT_NEAR(end.total_energy, start.total_energy, 1e-10 * start.total_energy);
  RecordProperty("energy_change_relative",
                 std::to_string((end.total_energy - start.total_energy) / start.total_energy));
  EXPECT_GT(sim.plastic_work(), 0.0);
}

// (K + 4G/3) Y / (2G) for plane-strain von Mises; sqrt(6/5) times that for eq. (16).
const double kHelVonMises = (kBulk + 4.0 * kShear / 3.0) * kYield / (2.0 * kShear);

// The hardening piston: Johnson-Cook linear work hardening (B = 2 GPa, n = 1 on Table I's A, no
// rate term) leaves the elastic precursor as it is (eps_p = 0 up to the elastic limit: the same
// speed and HEL) and flows at more than A behind it. (With 2024-T351's n = 0.34 the HEL plateau
// reads 3.8 % high: the 1e-4 of plastic strain the numerical precursor front leaves raises
// Y = A + B eps^n by 6 % where the slope of eps^n is unbounded.)
INSTANTIATE_TEST_SUITE_P(
    BothCriteria, FlyerPlate,
    ::testing::Values(ImpactCase{"paper", "paper", std::sqrt(1.2) * kHelVonMises, {}},
                      ImpactCase{"plane_strain_von_mises", "plane_strain_von_mises", kHelVonMises, {}},
                      ImpactCase{"johnson_cook_hardening",
                                 "plane_strain_von_mises",
                                 kHelVonMises,
                                 {"material[0].strength.model=\"johnson_cook\"",
                                  "material[0].strength.hardening_modulus=2.0e9",
                                  "material[0].strength.hardening_exponent=1.0"}}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(FlyerPlate, SecondOrderResolvesThePrecursorMoreSharply) {
  // Columns across the precursor's rise from 10% to 90% of the elastic limit, at 2 us.
  auto rise_width = [&](const char* reconstruction) {
    const Problem problem = load_deck(kDeck, {std::string("run.reconstruction=\"") + reconstruction + "\""});
    Simulation sim(problem.domain, problem.materials, problem.particles, problem.run);
    run_to(sim, 2.0e-6);
    const double hel = std::sqrt(1.2) * kHelVonMises;
    const auto profile = column_means(sim.particles(), kSpacing,
                                      [&](std::size_t i) { return -stress_xx(sim.particles(), i); });
    return (rightmost_crossing(profile, kSpacing, 0.1 * hel) -
            rightmost_crossing(profile, kSpacing, 0.9 * hel)) / kSpacing;
  };
  const double first = rise_width("first_order"), second = rise_width("muscl");
  RecordProperty("precursor_rise_cells_first_order", std::to_string(first));
  RecordProperty("precursor_rise_cells_muscl", std::to_string(second));
  EXPECT_LT(second, 0.8 * first) << "first order " << first << " cells, muscl " << second;
}

}  // namespace
}  // namespace tessera
