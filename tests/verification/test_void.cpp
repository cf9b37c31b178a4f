// Void particles and free surfaces (section 3.5): a solid surrounded by void behaves as in
// vacuum: no force, no work, no drag, a free surface at zero stress, volumetric error held
// small by the void's piston.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "tessera/diagnostics/totals.hpp"
#include "tessera/diagnostics/volume_error.hpp"
#include "tessera/eos/stiffened_gas.hpp"
#include "tessera/solver/simulation.hpp"
#include "tessera/solver/thermodynamics.hpp"

namespace tessera {
namespace {

constexpr double kRho0 = 2785.0, kC0 = 5328.0, kShear = 2.76e10;

// Table I aluminium; material 0 with strength (yield stress given), material 1 the void's
// stiffened gas with aluminium's properties and no strength, as the paper uses.
MaterialTable aluminium_and_void(double yield_stress) {
  auto eos = std::make_shared<StiffenedGas>(kRho0, kC0, 2.0, 1.338, -std::numeric_limits<double>::infinity());
  Material solid;
  solid.name = "aluminium";
  solid.eos = eos;
  solid.hugoniot_slope = 1.338;
  solid.strength = std::make_shared<ElasticPerfectlyPlastic>(kShear, yield_stress);
  Material vacuum = solid;
  vacuum.name = "void";
  vacuum.strength = nullptr;
  return {solid, vacuum};
}

struct VoidProblem {
  Domain domain;
  Particles particles;
};

// A square lattice of spacing h over the domain (jittered by `jitter` spacings); particles
// inside `solid` are aluminium moving at `velocity`, the rest void at rest.
VoidProblem block_in_void(const Domain& d, const Domain& solid, double h, double jitter,
                    double velocity_x, unsigned seed = 1) {
  VoidProblem s{d, {}};
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> shake(-jitter, jitter);
  const int nx = static_cast<int>(std::lround(d.width() / h));
  const int ny = static_cast<int>(std::lround(d.height() / h));
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const double x = d.x_min + (i + 0.5) * h, y = d.y_min + (j + 0.5) * h;
      const bool in_solid = solid.contains(x, y);
      s.particles.add(x + shake(rng) * h, y + shake(rng) * h, in_solid ? velocity_x : 0.0, 0.0,
                      kRho0 * h * h, kRho0, 0.0, in_solid ? 0 : 1, !in_solid);
    }
  return s;
}

double largest_surface_volume_error(const Simulation& sim) {
  return tessera::largest_surface_volume_error(sim.mesh(), sim.coordinates(), sim.particles());
}

// A block at rest in a stirred void (random pressures up to 0.1 GPa), run for `steps` steps
// with the void moving as `motion` says: the fastest speed in the block, the largest surface
// volumetric error (every `every` steps) and the total energy before and after.
struct StirredVoidRun {
  double fastest_solid = 0.0, worst_surface_error = 0.0;
  double energy_before = 0.0, energy_after = 0.0;
  long rebuilds = 0;
};

StirredVoidRun block_at_rest_in_stirred_void(VoidMotion motion, int steps, int every) {
  VoidProblem s = block_in_void(Domain{0, 0.02, 0, 0.02}, Domain{0.005, 0.015, 0.005, 0.015}, 1e-3, 0.2, 0.0);
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> stir(0.0, 1e8 / kRho0);  // (gamma0 - 1) rho e up to 0.1 GPa
  for (std::size_t i = 0; i < s.particles.size(); ++i)
    if (s.particles.is_void[i]) s.particles.internal_energy[i] = stir(rng);
  RunControl run;
  run.end_time = 1.0;
  run.mesh_rebuild_every = 5;
  run.void_control.motion = motion;
  run.void_control.flow_time = 1e-5;
  Simulation sim(s.domain, aluminium_and_void(3e8), s.particles, run);
  StirredVoidRun r;
  r.energy_before = compute_totals(sim.particles()).total_energy;
  for (int k = 0; k < steps; ++k) {
    sim.step(1e30);
    if (k % every == 0) r.worst_surface_error = std::max(r.worst_surface_error, largest_surface_volume_error(sim));
  }
  for (std::size_t i = 0; i < sim.particles().size(); ++i)
    if (!sim.particles().is_void[i])
      r.fastest_solid = std::max(r.fastest_solid, std::hypot(sim.particles().u[i], sim.particles().v[i]));
  r.energy_after = compute_totals(sim.particles()).total_energy;
  r.rebuilds = sim.rebuild_count();
  return r;
}

TEST(Void, BlockAtRestInVoidStaysAtRest) {
  // The void is stirred while the block is at rest: the void sloshes about, but it may exert
  // no force on the block (criterion ii), and its piston must keep the block's surface cells
  // at their volume (criterion iii).
  const StirredVoidRun r = block_at_rest_in_stirred_void(VoidMotion::kinematic, 10000, 100);
  RecordProperty("largest_surface_volume_error", std::to_string(r.worst_surface_error));
  EXPECT_LT(r.fastest_solid, 1e-9 * kC0);
  EXPECT_LT(r.worst_surface_error, 0.01);
  EXPECT_NEAR(r.energy_after, r.energy_before, 1e-10 + 1e-10 * r.energy_before);
}

// The same with the paper's void (section 3.5, `[void] motion = "paper"`): a fluid with
// aluminium's equation of state, its flow and its Riemann problems, the block's surface held
// by the piston of eqs. (47)-(48), and the faces between void cells holding their vertices
// too (mesh/vertex_motion.hpp). The stirred void's pressure may still exert no force on the
// block (criterion ii), and the piston keeps its surface cells within 1 % of their volume.
TEST(Void, PaperVoidStirredAroundABlockAtRestExertsNoForce) {
  const StirredVoidRun r = block_at_rest_in_stirred_void(VoidMotion::paper, 2000, 20);
  RecordProperty("largest_surface_volume_error", std::to_string(r.worst_surface_error));
  std::printf("paper void: fastest solid %.3g m/s, largest surface V_ERR %.4f %%, %ld rebuilds\n",
              r.fastest_solid, 100.0 * r.worst_surface_error, r.rebuilds);
  EXPECT_LT(r.fastest_solid, 1e-9 * kC0);
  EXPECT_LT(r.worst_surface_error, 0.01);
  EXPECT_NEAR(r.energy_after, r.energy_before, 1e-10 + 1e-10 * r.energy_before);
}

TEST(Void, BlockFlyingThroughVoidFeelsNoDrag) {
  const double speed = 500.0;
  const VoidProblem s = block_in_void(Domain{0, 0.04, 0, 0.02}, Domain{0.005, 0.015, 0.005, 0.015}, 1e-3, 0.0, speed);
  RunControl run;
  run.end_time = 1.0;
  run.mesh_rebuild_every = 1;
  run.void_control.flow_time = 1e-3 / speed;  // the time to cross one cell
  Simulation sim(s.domain, aluminium_and_void(3e8), s.particles, run);
  const Totals start = compute_totals(sim.particles());
  const double t_end = 0.01 / speed;  // half its length
  while (sim.time() < t_end) sim.step(t_end - sim.time());
  const Totals end = compute_totals(sim.particles());
  EXPECT_NEAR(end.momentum_x, start.momentum_x, 1e-10 * start.momentum_x);
  EXPECT_NEAR(end.momentum_y, 0.0, 1e-10 * start.momentum_x);
  EXPECT_NEAR(end.total_energy, start.total_energy, 1e-10 * start.total_energy);
  // Its shape: every solid particle has moved by speed x t exactly (a rigid translation). Void
  // particles come and go; the solid ones keep their order.
  const Particles& p = sim.particles();
  std::vector<std::size_t> solid_before, solid_after;
  for (std::size_t i = 0; i < s.particles.size(); ++i)
    if (!s.particles.is_void[i]) solid_before.push_back(i);
  for (std::size_t i = 0; i < p.size(); ++i)
    if (!p.is_void[i]) solid_after.push_back(i);
  ASSERT_EQ(solid_after.size(), solid_before.size());
  for (std::size_t k = 0; k < solid_after.size(); ++k) {
    const std::size_t i = solid_after[k], i0 = solid_before[k];
    EXPECT_NEAR(p.x[i], s.particles.x[i0] + speed * sim.time(), 1e-9);
    EXPECT_NEAR(p.y[i], s.particles.y[i0], 1e-9);
    EXPECT_NEAR(p.u[i], speed, 1e-9);
  }
  RecordProperty("largest_surface_volume_error", std::to_string(largest_surface_volume_error(sim)));
  EXPECT_LT(largest_surface_volume_error(sim), 0.01);
}

TEST(Void, FreeSurfaceDoublesTheParticleVelocityOfAnElasticWave) {
  // An elastic slab moving at -u0 stops against the left wall: the compression wave brings it
  // to rest (particle-velocity jump u0). At the free surface the wave reflects as a release and
  // the surface moves off at +u0: twice the wave's particle velocity (acoustic limit), and the
  // surface stress returns to zero.
  const double u0 = 10.0, h = 1e-4;
  VoidProblem s = block_in_void(Domain{0, 0.016, 0, 3 * h}, Domain{0, 0.010, 0, 3 * h}, h, 0.0, -u0);
  RunControl run;
  run.end_time = 1.0;
  run.mesh_rebuild_every = 5;
  run.void_control.flow_time = 1e-6;
  Simulation sim(s.domain, aluminium_and_void(1e12), s.particles, run);
  const Totals start = compute_totals(sim.particles());
  const double c_l = std::sqrt(kC0 * kC0 + 4.0 * kShear / (3.0 * kRho0));
  const double t_end = 0.010 / c_l + 0.3e-6;  // the wave has reached the surface and turned
  while (sim.time() < t_end) sim.step(t_end - sim.time());
  const Particles& p = sim.particles();
  // The outermost solid column.
  double surface_x = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (!p.is_void[i]) surface_x = std::max(surface_x, p.x[i]);
  double u_surface = 0.0, stress_surface = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (!p.is_void[i] && p.x[i] > surface_x - 0.5 * h) {
      u_surface += p.u[i];
      stress_surface += -p.pressure[i] + p.deviatoric_xx[i];
      ++n;
    }
  u_surface /= n;
  stress_surface /= n;
  RecordProperty("free_surface_velocity_jump_over_2u0", std::to_string((u_surface + u0) / (2.0 * u0)));
  RecordProperty("surface_stress_over_wave_stress", std::to_string(stress_surface / (kRho0 * c_l * u0)));
  EXPECT_NEAR(u_surface - (-u0), 2.0 * u0, 0.02 * 2.0 * u0);
  const double wave_stress = kRho0 * c_l * u0;
  EXPECT_LT(std::abs(stress_surface), 0.05 * wave_stress);
  EXPECT_NEAR(compute_totals(p).total_energy, start.total_energy, 1e-10 * start.total_energy);
}

}  // namespace
}  // namespace tessera

namespace tessera {
namespace {

// Two identical elastic aluminium blocks (different materials, so the face between them is a
// material interface) collide at +-u0 in a channel with void beyond their far ends. The
// collision compresses, the far free surfaces send back releases, and after 2L/c_L the
// interface would go into tension: a welded interface holds the blocks together, a
// frictionless one lets them part with their velocities reversed (an elastic rebound).
struct Collision {
  double left_momentum, right_momentum, initial_momentum, interface_stress;
  double energy_change;
};

Collision collide(bool frictionless) {
  const double u0 = 10.0, h = 1e-4;
  MaterialTable materials = aluminium_and_void(1e12);
  Material right = materials[0];
  right.name = "aluminium_right";
  materials.push_back(right);  // material 2
  VoidProblem s = block_in_void(Domain{0, 0.040, 0, 3 * h}, Domain{0.005, 0.035, 0, 3 * h}, h, 0.0, 0.0);
  for (std::size_t i = 0; i < s.particles.size(); ++i) {
    if (s.particles.is_void[i]) continue;
    const bool on_right = s.particles.x[i] > 0.020;
    s.particles.material[i] = on_right ? 2 : 0;
    s.particles.u[i] = on_right ? -u0 : u0;
  }
  RunControl run;
  run.end_time = 1.0;
  run.mesh_rebuild_every = 5;
  run.void_control.flow_time = 1e-6;
  run.frictionless_interfaces = frictionless;
  Simulation sim(s.domain, materials, s.particles, run);
  const double energy = compute_totals(sim.particles()).total_energy;
  const double c_l = std::sqrt(kC0 * kC0 + 4.0 * kShear / (3.0 * kRho0));
  // Just after the releases from the far ends have crossed the blocks (2L/c_L), when the
  // interface is first pulled: the gap it opens is not filled by void (that is fragmentation).
  const double t_end = 2.0 * 0.015 / c_l + 0.5e-6;
  while (sim.time() < t_end) sim.step(t_end - sim.time());
  Collision c{0, 0, 0, 0, 0};
  const Particles& p = sim.particles();
  int at_interface = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.is_void[i]) continue;
    (p.material[i] == 2 ? c.right_momentum : c.left_momentum) += p.mass[i] * p.u[i];
    c.initial_momentum += p.mass[i] * u0 / 2.0;  // each block's |momentum| at the start
    if (std::abs(p.x[i] - 0.020) < 2.0 * h + 0.5 * u0 * t_end) {
      c.interface_stress = std::max(c.interface_stress, -p.pressure[i] + p.deviatoric_xx[i]);
      ++at_interface;
    }
  }
  c.energy_change = (compute_totals(p).total_energy - energy) / energy;
  return c;
}

TEST(MaterialInterface, FrictionlessInterfaceLetsCollidingBlocksRebound) {
  const Collision frictionless = collide(true);
  // Elastic rebound: each block leaves with its momentum reversed.
  RecordProperty("left_block_momentum_over_initial", std::to_string(frictionless.left_momentum / frictionless.initial_momentum));
  RecordProperty("interface_tension_over_wave_stress", std::to_string(frictionless.interface_stress / (kRho0 * std::sqrt(kC0 * kC0 + 4.0 * kShear / (3.0 * kRho0)) * 10.0)));
  EXPECT_NEAR(frictionless.left_momentum, -frictionless.initial_momentum, 0.03 * frictionless.initial_momentum);
  EXPECT_NEAR(frictionless.right_momentum, frictionless.initial_momentum, 0.03 * frictionless.initial_momentum);
  // No tension across the parted interface.
  const double wave_stress = kRho0 * std::sqrt(kC0 * kC0 + 4.0 * kShear / (3.0 * kRho0)) * 10.0;
  EXPECT_LT(frictionless.interface_stress, 0.02 * wave_stress);
  EXPECT_NEAR(frictionless.energy_change, 0.0, 1e-10);
  // A welded interface holds the blocks together in tension, which already pulls them back.
  const Collision welded = collide(false);
  RecordProperty("welded_interface_tension_over_wave_stress", std::to_string(welded.interface_stress / wave_stress));
  RecordProperty("welded_left_block_momentum_over_initial", std::to_string(welded.left_momentum / welded.initial_momentum));
  EXPECT_GT(welded.left_momentum, frictionless.left_momentum + 0.1 * welded.initial_momentum);
  EXPECT_GT(welded.interface_stress, 0.3 * wave_stress);
  EXPECT_NEAR(welded.energy_change, 0.0, 1e-10);
}

}  // namespace
}  // namespace tessera

namespace tessera {
namespace {

TEST(Void, ThinLigamentPulledApartFragmentsAndTheRunGoesOn) {
  // An aluminium strip four cells thick, its halves pulled apart at +-200 m/s, with a tension
  // limit of 0.1 GPa: it necks and breaks. At the rebuilds the void moves into the gap, the
  // two halves stop sharing faces, and the run carries on with both parts, energy conserved.
  const double h = 2e-4, u0 = 200.0;
  const int nx = 80, ny = 20;
  MaterialTable materials = aluminium_and_void(3e8);
  materials[0].eos = std::make_shared<StiffenedGas>(kRho0, kC0, 2.0, 1.338, -0.1e9);
  Particles p;
  const double middle_x = 0.5 * nx * h, middle_y = 0.5 * ny * h;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const double x = (i + 0.5) * h, y = (j + 0.5) * h;
      const bool solid = std::abs(y - middle_y) < 2 * h && std::abs(x - middle_x) < 0.3 * nx * h;
      p.add(x, y, solid ? (x < middle_x ? -u0 : u0) : 0.0, 0.0, kRho0 * h * h, kRho0, 0.0,
            solid ? 0 : 1, !solid);
    }
  RunControl run;
  run.end_time = 1.0;
  run.mesh_rebuild_every = 1;
  run.void_control.flow_time = h / u0;
  Simulation sim(Domain{0, nx * h, 0, ny * h}, materials, p, run);
  const double energy = compute_totals(sim.particles()).total_energy;
  while (sim.time() < 8e-6) sim.step(8e-6 - sim.time());
  const Mesh& m = sim.mesh();
  const Particles& q = sim.particles();
  int joining = 0;
  for (std::size_t f = 0; f < m.n_faces(); ++f) {
    if (m.is_wall_face(f)) continue;
    const int l = m.face_left[f], r = m.face_right[f];
    if (!q.is_void[l] && !q.is_void[r] && (p.x[l] < middle_x) != (p.x[r] < middle_x)) ++joining;
  }
  EXPECT_EQ(joining, 0) << "the halves are still joined";
  double left_edge = -1.0, right_edge = 1.0;  // the facing ends of the two parts
  for (std::size_t i = 0; i < q.size(); ++i) {
    if (q.is_void[i]) continue;
    if (p.x[i] < middle_x) left_edge = std::max(left_edge, q.x[i]);
    else right_edge = std::min(right_edge, q.x[i]);
  }
  int void_in_gap = 0;
  for (std::size_t i = 0; i < q.size(); ++i)
    if (q.is_void[i] && q.x[i] > left_edge && q.x[i] < right_edge && std::abs(q.y[i] - middle_y) < 2 * h)
      ++void_in_gap;
  RecordProperty("gap_mm", std::to_string((right_edge - left_edge) * 1e3));
  EXPECT_GT(right_edge - left_edge, 4 * h);
  EXPECT_GT(void_in_gap, 0);
  EXPECT_NEAR(compute_totals(q).total_energy, energy, 1e-10 * energy);
}

}  // namespace
}  // namespace tessera

namespace tessera {
namespace {

TEST(Void, CrushedWedgeBetweenClosingBlocksIsRemovedAndTheMaterialsConserve) {
  // Two aluminium blocks close at 3 km/s (+-1.5 km/s) on a wedge of void: the left block's face
  // is slanted, so the gap is 4 cells wide at the top and nothing at the bottom, where they
  // touch at t = 0; nothing reaches the walls. This is the wedge between the paper's round projectile and its plate
  // (section 4.4), where a hydrodynamic void was crushed. The squeezed void is removed, the
  // blocks meet, and the materials' momentum and total energy stay at their initial values.
  const double h = 2e-4, u0 = 1500.0;
  const int nx = 60, ny = 60;  // room for the jets squeezed out of the closing gap
  Particles p;
  const double middle = 0.5 * nx * h, top = 0.65 * ny * h, bottom = 0.35 * ny * h;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const double x = (i + 0.5) * h, y = (j + 0.5) * h;
      const bool band = y > bottom && y < top;
      const double face = middle - 4 * h * (y - bottom) / (top - bottom);  // the slanted face
      const bool left = band && x < face && x > 0.25 * nx * h;
      const bool right = band && x > middle && x < 0.75 * nx * h;
      const bool solid = left || right;
      p.add(x, y, left ? u0 : right ? -u0 : 0.0, 0.0, kRho0 * h * h, kRho0, 0.0, solid ? 0 : 1,
            !solid);
    }
  RunControl run;
  run.end_time = 1.0;
  run.cfl = 0.3;
  run.mesh_rebuild_every = 3;
  run.void_control.flow_time = 2e-6;
  Simulation sim(Domain{0, nx * h, 0, ny * h}, aluminium_and_void(3e8), p, run);
  const Totals start = compute_totals(sim.particles());
  const double t_end = 6 * h / u0;  // past the closing of the 4-cell gap (at 4 h / 2 u0)
  while (sim.time() < t_end) sim.step(t_end - sim.time());
  const Totals end = compute_totals(sim.particles());
  RecordProperty("void_removed", std::to_string(sim.void_removed()));
  EXPECT_GT(sim.void_removed(), 0);
  EXPECT_NEAR(end.total_energy, start.total_energy, 1e-12 * start.total_energy);
  EXPECT_NEAR(end.momentum_x, start.momentum_x, 1e-12 * start.kinetic_energy / u0);
  EXPECT_NEAR(end.momentum_y, start.momentum_y, 1e-12 * start.kinetic_energy / u0);
  EXPECT_NEAR(end.mass, start.mass, 1e-14 * start.mass);
}

// An aluminium block with a bubble of four void particles in its middle, moving at -200 m/s;
// `into_wall`: the block starts on the wall x = 0 and is stopped by it, else it flies through
// void. Returns the number of void particles left inside the block at t = 2 us.
int void_left_in_block(bool into_wall) {
  const double h = 2e-4, speed = 200.0;
  const double x0 = into_wall ? 0.0 : 0.002;
  VoidProblem s = block_in_void(Domain{0, 0.012, 0, 0.004}, Domain{x0, x0 + 0.006, 0, 0.004}, h,
                                0.0, -speed);
  Particles& p = s.particles;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (std::abs(p.x[i] - (x0 + 0.003)) < h && std::abs(p.y[i] - 0.002) < h) {
      p.is_void[i] = 1;
      p.material[i] = 1;
    }
  RunControl run;
  run.end_time = 1.0;
  run.cfl = 0.3;
  run.mesh_rebuild_every = 3;
  run.void_control.flow_time = 4e-6;
  Simulation sim(s.domain, aluminium_and_void(3e8), p, run);
  const Totals start = compute_totals(sim.particles());
  const double t_end = 2e-6;
  while (sim.time() < t_end) sim.step(t_end - sim.time());
  const Totals end = compute_totals(sim.particles());
  EXPECT_NEAR(end.total_energy, start.total_energy, 1e-12 * start.total_energy);
  const Particles& q = sim.particles();
  double left = 1e30, right = -1e30;
  for (std::size_t i = 0; i < q.size(); ++i)
    if (!q.is_void[i]) {
      left = std::min(left, q.x[i]);
      right = std::max(right, q.x[i]);
    }
  int inside = 0;
  for (std::size_t i = 0; i < q.size(); ++i)
    if (q.is_void[i] && q.x[i] > left + 2 * h && q.x[i] < right - 2 * h) ++inside;
  return inside;
}

TEST(Void, BubbleClosesWhenTheMaterialIsCompressedAndStaysOpenOtherwise) {
  // Stopped by the wall, the block carries p = rho0 (c0 + s u) u = 3.1 GPa (stiffened-gas
  // Hugoniot), ten times the yield stress and above the ~1 GPa that collapses a cylindrical
  // hole in it ((Y / sqrt 3)(1 + ln(G / Y))). The wave reaches the bubble (3 mm from the wall)
  // at ~0.55 us; the hole's faces then move in at about twice the particle velocity (400 m/s,
  // the free-surface doubling) and close its 0.4 mm in ~0.5 us: by 2 us the bubble is gone and
  // its void particles removed (the run's own closing time is 1.25-1.5 us). Flying freely, the
  // block is unstressed: the bubble keeps all four particles.
  EXPECT_EQ(void_left_in_block(true), 0);
  EXPECT_EQ(void_left_in_block(false), 4);
}

}  // namespace
}  // namespace tessera
