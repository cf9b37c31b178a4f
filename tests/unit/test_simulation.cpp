// The time loop on closed boxes: rest stays rest, conservation to round-off (sections 3.1-3.3).
#include <gtest/gtest.h>

#include <cmath>
#include <omp.h>

#include <random>

#include "tessera/diagnostics/totals.hpp"
#include "tessera/eos/ideal_gas.hpp"
#include "tessera/solver/simulation.hpp"
#include "tessera/solver/thermodynamics.hpp"

namespace tessera {
namespace {

MaterialTable ideal_gas_table(double gamma) {
  auto eos = std::make_shared<IdealGas>(gamma);
  return {fluid_material("gas", eos)};
}

// Points on a jittered square lattice in the unit box, uniform gas.
Particles jittered_gas(int n_side, double jitter, double density, double pressure, double gamma,
                       unsigned seed) {
  Particles p;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> shake(-jitter, jitter);
  const double h = 1.0 / n_side;
  for (int j = 0; j < n_side; ++j)
    for (int i = 0; i < n_side; ++i)
      p.add((i + 0.5 + shake(rng)) * h, (j + 0.5 + shake(rng)) * h, 0, 0, density * h * h,
            density, pressure / ((gamma - 1.0) * density), 0, false);
  return p;
}

TEST(Simulation, UniformStateAtRestStaysAtRestOnARandomMesh) {
  const double gamma = 1.4;
  RunControl run;
  run.end_time = 1.0;
  run.mesh_rebuild_every = 5;
  Simulation sim(Domain{0, 1, 0, 1}, ideal_gas_table(gamma), jittered_gas(30, 0.3, 1.0, 1.0, gamma, 4),
                 run);
  const double c = std::sqrt(gamma);
  for (int s = 0; s < 1000; ++s) sim.step(1e30);
  double fastest = 0.0;
  for (std::size_t i = 0; i < sim.particles().size(); ++i)
    fastest = std::max(fastest, std::hypot(sim.particles().u[i], sim.particles().v[i]));
  EXPECT_LT(fastest, 1e-10 * c);
  EXPECT_GT(sim.rebuild_count(), 150);
}

class ClosedBoxBlast : public ::testing::TestWithParam<Reconstruction> {};

TEST_P(ClosedBoxBlast, ConservesMassEnergyAndSymmetricMomentum) {
  const double gamma = 1.4;
  Particles p = jittered_gas(40, 0.0, 1.0, 0.1, gamma, 1);
  // A hot square in the centre; the lattice and the blast are mirror symmetric.
  for (std::size_t i = 0; i < p.size(); ++i)
    if (std::abs(p.x[i] - 0.5) < 0.1 && std::abs(p.y[i] - 0.5) < 0.1)
      p.internal_energy[i] = 10.0 / ((gamma - 1.0) * 1.0);
  RunControl run;
  run.end_time = 0.1;
  run.mesh_rebuild_every = 3;
  run.reconstruction = GetParam();
  Simulation sim(Domain{0, 1, 0, 1}, ideal_gas_table(gamma), p, run);
  const Totals start = compute_totals(sim.particles());
  while (sim.time() < 0.1) sim.step(0.1 - sim.time());
  const Totals end = compute_totals(sim.particles());
  EXPECT_EQ(end.mass, start.mass);
  EXPECT_NEAR(end.total_energy, start.total_energy, 1e-12 * start.total_energy);
  EXPECT_GT(end.kinetic_energy, 0.05 * start.total_energy);  // the blast did move the gas
  // Momentum scale: total mass x a typical post-blast speed sqrt(2 KE / M).
  const double scale = end.mass * std::sqrt(2.0 * end.kinetic_energy / end.mass);
  EXPECT_NEAR(end.momentum_x, 0.0, 1e-12 * scale);
  EXPECT_NEAR(end.momentum_y, 0.0, 1e-12 * scale);
}

INSTANTIATE_TEST_SUITE_P(BothOrders, ClosedBoxBlast,
                         ::testing::Values(Reconstruction::first_order, Reconstruction::muscl),
                         [](const auto& info) {
                           return info.param == Reconstruction::muscl ? "muscl" : "first_order";
                         });

}  // namespace
}  // namespace tessera

namespace tessera {
namespace {

TEST(ThreadCount, ResultsAreBitwiseIndependentOfTheNumberOfThreads) {
  const double gamma = 1.4;
  Particles p = jittered_gas(30, 0.25, 1.0, 0.1, gamma, 8);
  for (std::size_t i = 0; i < p.size(); ++i)
    if (std::hypot(p.x[i] - 0.4, p.y[i] - 0.55) < 0.15) p.internal_energy[i] *= 50.0;
  RunControl run;
  run.end_time = 1.0;
  run.mesh_rebuild_every = 2;
  auto run_with = [&](int threads) {
    omp_set_num_threads(threads);
    Simulation sim(Domain{0, 1, 0, 1}, ideal_gas_table(gamma), p, run);
    for (int s = 0; s < 60; ++s) sim.step(1e30);
    return sim.particles();
  };
  const Particles one = run_with(1), two = run_with(2);
  omp_set_num_threads(1);
  for (std::size_t i = 0; i < one.size(); ++i) {
    ASSERT_EQ(one.x[i], two.x[i]);
    ASSERT_EQ(one.u[i], two.u[i]);
    ASSERT_EQ(one.density[i], two.density[i]);
    ASSERT_EQ(one.internal_energy[i], two.internal_energy[i]);
  }
}

}  // namespace
}  // namespace tessera

namespace tessera {
namespace {

TEST(Strength, FluidsAreUntouchedByTheDeviatoricOperator) {
  // The same gas blast with and without a (unused) strength material in the table: the
  // deviatoric operator then runs every step but must leave the gas bitwise as the
  // foundation's gas dynamics computes it.
  const double gamma = 1.4;
  Particles p = jittered_gas(20, 0.2, 1.0, 0.1, gamma, 12);
  for (std::size_t i = 0; i < p.size(); ++i)
    if (std::hypot(p.x[i] - 0.5, p.y[i] - 0.5) < 0.2) p.internal_energy[i] *= 20.0;
  RunControl run;
  run.end_time = 1.0;
  MaterialTable fluid_only = ideal_gas_table(gamma);
  MaterialTable with_solid = fluid_only;
  Material solid = fluid_material("solid", std::make_shared<IdealGas>(gamma));
  solid.strength = std::make_shared<ElasticPerfectlyPlastic>(1.0, 1.0);
  with_solid.push_back(solid);
  Simulation a(Domain{0, 1, 0, 1}, fluid_only, p, run), b(Domain{0, 1, 0, 1}, with_solid, p, run);
  for (int s = 0; s < 40; ++s) {
    a.step(1e30);
    b.step(1e30);
  }
  for (std::size_t i = 0; i < p.size(); ++i) {
    ASSERT_EQ(a.particles().u[i], b.particles().u[i]);
    ASSERT_EQ(a.particles().internal_energy[i], b.particles().internal_energy[i]);
    ASSERT_EQ(a.particles().x[i], b.particles().x[i]);
  }
  EXPECT_EQ(b.plastic_work(), 0.0);
}

}  // namespace
}  // namespace tessera

namespace tessera {
namespace {

// A particle squeezed against a wall never crosses it (solver/simulation.cpp, move_particles):
// cold gas streaming at 5 m/s into the wall x = 0, one particle of the first column a ten-
// thousandth of the spacing from the wall. Its cell's centroid moves toward the wall at about
// half the stream's speed, a hundred times its distance in one step. It is already nearer the
// wall than its standoff (5 % of its size), so it comes no nearer, and the run goes on (the mesh
// would have no cell for it).
// A step cut short to land on an output time (step(max_dt) below the stable step) does not
// hold back the next: its growth limit (run.dt_max_growth) starts from the step the limits
// allowed, not from the short one. Gas at rest keeps its stable step, so the step after the
// cut is that step again, where growing from the cut would give 1.1 x 1e-3 of it.
TEST(Simulation, AStepCutShortForAnOutputTimeDoesNotHoldBackTheNext) {
  const double gamma = 1.4;
  RunControl run;
  run.end_time = 1.0;
  Simulation sim(Domain{0, 1, 0, 1}, ideal_gas_table(gamma),
                 jittered_gas(10, 0.1, 1.0, 1.0, gamma, 3), run);
  for (int s = 0; s < 3; ++s) sim.step(1e30);
  const double stable = sim.last_dt();
  EXPECT_DOUBLE_EQ(sim.step(1e-3 * stable), 1e-3 * stable);
  EXPECT_NEAR(sim.step(1e30), stable, 1e-9 * stable);
}

TEST(Simulation, AParticleSqueezedAgainstAWallNeverCrossesIt) {
  const double gamma = 1.4;
  Particles p = jittered_gas(10, 0.0, 1.0, 1e-3, gamma, 1);
  for (std::size_t i = 0; i < p.size(); ++i) p.u[i] = -5.0;
  p.x[30] = 1e-5;  // the first column's fourth particle, next to the wall
  RunControl run;
  run.end_time = 1.0;
  Simulation sim(Domain{0, 1, 0, 1}, ideal_gas_table(gamma), p, run);
  for (int s = 0; s < 5; ++s) {
    sim.step(1e30);
    for (std::size_t i = 0; i < sim.particles().size(); ++i) ASSERT_GT(sim.particles().x[i], 0.0) << i;
  }
  EXPECT_GE(sim.particles().x[30], 1e-5);  // halving alone would have brought it nearer
}

}  // namespace
}  // namespace tessera
