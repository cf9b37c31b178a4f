// Inflow apertures (paper section 4.4): particles enter through a segment of a wall a layer at
// a time, at the given speed and spacing, and the mesh stays whole: the cells tile the box.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "tessera/eos/stiffened_gas.hpp"
#include "tessera/solver/simulation.hpp"

namespace tessera {
namespace {

constexpr double kRho0 = 2785.0, kC0 = 5328.0;
constexpr double kSpacing = 1e-3;

// Table I aluminium: material 0 with strength, material 1 the void's stiffened gas.
MaterialTable aluminium_and_void() {
  auto eos = std::make_shared<StiffenedGas>(kRho0, kC0, 2.0, 1.338,
                                            -std::numeric_limits<double>::infinity());
  Material solid{};
  solid.name = "aluminium";
  solid.eos = eos;
  solid.hugoniot_slope = 1.338;
  solid.strength = std::make_shared<ElasticPerfectlyPlastic>(2.76e10, 3e8);
  Material vacuum = solid;
  vacuum.name = "void";
  vacuum.strength = nullptr;
  return {solid, vacuum};
}

// A square lattice of spacing kSpacing over the domain: aluminium at rest inside `solid`,
// void moving at (void_u, 0) elsewhere.
Particles lattice(const Domain& d, const Domain& solid, double void_u) {
  Particles p;
  const int nx = static_cast<int>(std::lround(d.width() / kSpacing));
  const int ny = static_cast<int>(std::lround(d.height() / kSpacing));
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const double x = d.x_min + (i + 0.5) * kSpacing, y = d.y_min + (j + 0.5) * kSpacing;
      const bool in_solid = solid.contains(x, y);
      p.add(x, y, in_solid ? 0.0 : void_u, 0.0, kRho0 * kSpacing * kSpacing, kRho0, 0.0,
            in_solid ? 0 : 1, !in_solid);
    }
  return p;
}

// Void entering through the whole x_min wall.
InflowSpec void_inflow(const Domain& d, double speed) {
  InflowSpec spec;
  spec.wall = Side::x_min;
  spec.from = d.y_min;
  spec.to = d.y_max;
  spec.speed = speed;
  spec.spacing = kSpacing;
  spec.material = 1;
  spec.is_void = true;
  spec.density = kRho0;
  return spec;
}

double total_cell_area(const Simulation& sim) {
  double area = 0.0;
  for (double a : sim.mesh().cell_area) area += a;
  return area;
}

RunControl run_with(const InflowSpec& inflow) {
  RunControl run;
  run.end_time = 1.0;
  run.mesh_rebuild_every = 3;  // the paper's N_recon for the impact (section 4.4)
  run.cfl = 0.3;
  run.void_control.flow_time = 1e-5;
  run.inflow = {inflow};
  return run;
}

TEST(InflowAperture, EachLayerAddsOneRowAndTheCellsTileTheBox) {
  // A void stream at the inflow speed fills a long box: one layer enters every
  // spacing / speed, before the shock reflected from the far wall comes back.
  const Domain d{0.0, 0.1, 0.0, 0.01};
  const double speed = 1000.0;
  Simulation sim(d, aluminium_and_void(), lattice(d, Domain{1, 1, 1, 1}, speed),
                 run_with(void_inflow(d, speed)));
  const std::size_t start = sim.particles().size();
  const std::size_t per_layer = 10;  // segment length / spacing
  const int layers = 10;
  const double end = (layers + 0.5) * kSpacing / speed;
  std::size_t count = start;
  while (sim.time() < end) {
    sim.step(end - sim.time());
    ASSERT_NEAR(total_cell_area(sim), d.area(), 1e-12 * d.area()) << "t = " << sim.time();
    ASSERT_EQ(sim.mesh().n_cells, sim.particles().size());
    // A new layer lies between half a spacing and half a spacing plus this step's travel in
    // from the wall: one spacing behind the layer before it.
    const Particles& p = sim.particles();
    for (std::size_t i = count; i < p.size(); ++i) {
      EXPECT_GE(p.x[i], 0.5 * kSpacing * (1.0 - 1e-12));
      EXPECT_LE(p.x[i], 0.5 * kSpacing + speed * sim.last_dt() * (1.0 + 1e-9));
    }
    count = p.size();
  }
  // Void piling up against the far wall is removed (solver/void_population.hpp): count it.
  EXPECT_EQ(static_cast<long>(sim.particles().size() - start) + sim.void_removed() -
                sim.void_added(),
            layers * per_layer);
}

TEST(InflowAperture, InflowingParticlesMoveInAtTheGivenSpeed) {
  const Domain d{0.0, 0.1, 0.0, 0.01};
  const double speed = 1000.0;
  Simulation sim(d, aluminium_and_void(), lattice(d, Domain{1, 1, 1, 1}, speed),
                 run_with(void_inflow(d, speed)));
  const std::size_t start = sim.particles().size();
  const double end = 5.5 * kSpacing / speed;
  while (sim.time() < end) sim.step(end - sim.time());
  const Particles& p = sim.particles();
  // Void piled against the far wall is removed, closing up the arrays; none is added.
  ASSERT_EQ(sim.void_added(), 0);
  const std::size_t first_new = start - static_cast<std::size_t>(sim.void_removed());
  ASSERT_GT(p.size(), first_new);
  for (std::size_t i = first_new; i < p.size(); ++i) {
    EXPECT_NEAR(p.u[i], speed, 1e-9 * speed) << "particle " << i;
    EXPECT_NEAR(p.v[i], 0.0, 1e-9 * speed) << "particle " << i;
    EXPECT_NEAR(p.density[i], kRho0, 1e-9 * kRho0) << "particle " << i;
  }
  // The first layer entered at t = spacing / speed at half a spacing in: it is now where the
  // inflow speed has carried it.
  EXPECT_NEAR(p.x[first_new], 0.5 * kSpacing + speed * (end - kSpacing / speed), 0.1 * kSpacing);
}

TEST(InflowAperture, VoidInflowLeavesABlockAtRest) {
  // Void pours in at 500 m/s and piles up against an aluminium block at rest: the void exerts
  // no force on the solid (section 3.5, criterion ii), so the block stays at rest.
  const Domain d{0.0, 0.04, 0.0, 0.02};
  const Domain block{0.02, 0.03, 0.005, 0.015};
  Simulation sim(d, aluminium_and_void(), lattice(d, block, 0.0), run_with(void_inflow(d, 500.0)));
  const std::size_t start = sim.particles().size();
  const double end = 20e-6;
  while (sim.time() < end) {
    sim.step(end - sim.time());
    ASSERT_NEAR(total_cell_area(sim), d.area(), 1e-12 * d.area()) << "t = " << sim.time();
  }
  // 500 m/s x 20 us = 10 spacings: a layer of 20 every 2 us from t = 2 us (void squeezed
  // against the block is removed and void split elsewhere: count what the aperture let in).
  const long admitted = static_cast<long>(sim.particles().size() - start) + sim.void_removed() -
                        sim.void_added();
  EXPECT_GE(admitted, 9 * 20);
  EXPECT_LE(admitted, 10 * 20);
  double fastest = 0.0;
  const Particles& p = sim.particles();
  for (std::size_t i = 0; i < p.size(); ++i)
    if (!p.is_void[i]) fastest = std::max(fastest, std::hypot(p.u[i], p.v[i]));
  EXPECT_LT(fastest, 1e-6);
}

}  // namespace
}  // namespace tessera
