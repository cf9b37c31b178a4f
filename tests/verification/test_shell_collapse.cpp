// The paper's first problem (section 4.2): a thick cylindrical beryllium shell (R0 = 80 mm,
// R1 = 100 mm; Osborne EOS, elastic-perfectly plastic) collapsing in vacuum from the radial
// velocity u_r = u0 R0 / r (eq. 55). With u0 = 417.1 m/s the incompressible analysis of the
// Appendix (Table II) stops the inner surface at r0' = 50 mm, the outer at r1' = 78.10 mm.
// Reduced resolution (10 rings x 128 around, a quarter of the shell between two mirror
// walls), so the run fits in the test suite; the paper's Table III is at 20 x 256.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <utility>
#include <vector>
#include <limits>

#include "tessera/diagnostics/totals.hpp"
#include "tessera/diagnostics/volume_error.hpp"
#include "tessera/eos/osborne.hpp"
#include "tessera/eos/stiffened_gas.hpp"
#include "tessera/solver/simulation.hpp"

namespace tessera {
namespace {

constexpr double kInner = 0.080, kOuter = 0.100, kBox = 0.110;  // the box's side [m]
constexpr int kRings = 10, kPerRing = 128;  // around the full circle
constexpr double kU0 = 417.1, kStopInner = 0.050, kStopOuter = 0.0781;

MaterialTable beryllium_and_void() {
  // Section 4.2.1, in the paper's g-cm-us-Mbar units.
  const OsborneParameters be{0.951168, 0.345301, -0.345301, 0.926914, 2.948420,
                             0.507979, 0.564362, 0.620422,  0.800000, 1.845,    -0.10};
  Material beryllium;
  beryllium.name = "beryllium";
  beryllium.eos = std::make_shared<Osborne>(be, 1.124);
  beryllium.hugoniot_slope = 1.124;
  beryllium.strength = std::make_shared<ElasticPerfectlyPlastic>(1.51e11, 3.3e8);  // Table I
  Material vacuum;  // the void: aluminium's stiffened gas (Table I), as the paper chose
  vacuum.name = "void";
  vacuum.eos = std::make_shared<StiffenedGas>(2785.0, 5328.0, 2.0, 1.338,
                                              -std::numeric_limits<double>::infinity());
  vacuum.hugoniot_slope = 1.338;
  return {beryllium, vacuum};
}

// Rings of particles in the quarter x, y > 0: the shell's kRings rings at the centres of equal
// radial steps, so the Voronoi faces with the void rings either side lie at R0 and R1; void
// rings continue inwards at the same step and outwards to the box corner, with as many
// particles per ring as keep the spacing near the radial step.
Particles shell_and_void(double box) {
  Particles p;
  const double dr = (kOuter - kInner) / kRings;
  const double quarter = 0.5 * M_PI;
  auto ring = [&](double r, int n, bool shell) {
    for (int j = 0; j < n; ++j) {
      const double theta = (j + 0.5) * quarter / n;
      const double x = r * std::cos(theta), y = r * std::sin(theta);
      if (x >= box || y >= box) continue;
      const double u = shell ? -kU0 * kInner / r : 0.0;  // eq. (55), inwards
      p.add(x, y, u * std::cos(theta), u * std::sin(theta), 0.0, shell ? 1845.0 : 2785.0, 0.0,
            shell ? 0 : 1, !shell);
    }
  };
  auto around = [&](double r) { return std::max(1, static_cast<int>(std::lround(quarter * r / dr))); };
  for (double r = kInner - 0.5 * dr; r > 0.0; r -= dr) ring(r, r > kInner - 3 * dr ? kPerRing / 4 : around(r), false);
  for (int i = 0; i < kRings; ++i) ring(kInner + (i + 0.5) * dr, kPerRing / 4, true);
  for (double r = kOuter + 0.5 * dr; r < std::sqrt(2.0) * box + dr; r += dr)
    ring(r, r < kOuter + 3 * dr ? kPerRing / 4 : around(r), false);
  return p;
}

// Mean radius of the Voronoi vertices on the shell's inner (or outer) free surface.
double surface_radius(const Simulation& sim, bool inner) {
  const Mesh& m = sim.mesh();
  const Particles& p = sim.particles();
  double sum = 0.0;
  int n = 0;
  for (std::size_t f = 0; f < m.n_faces(); ++f) {
    if (m.is_wall_face(f)) continue;
    const int l = m.face_left[f], r = m.face_right[f];
    if (p.is_void[l] == p.is_void[r]) continue;
    const int shell = p.is_void[l] ? r : l, vacuum = p.is_void[l] ? l : r;
    const bool is_inner = std::hypot(p.x[vacuum], p.y[vacuum]) < std::hypot(p.x[shell], p.y[shell]);
    if (is_inner != inner) continue;
    for (int v : {m.face_vertex_a[f], m.face_vertex_b[f]}) {
      sum += std::hypot(m.vertex_x[v], m.vertex_y[v]);
      ++n;
    }
  }
  return sum / n;
}

// Eq. (57): the RMS over the shell's particles of the deviation of each particle's radius from
// the mean radius of its ring, %. The shell's particles keep their order (void particles come
// and go), so ring[k] is the ring of the k-th shell particle.
double symmetry_sigma(const Particles& p, const std::vector<int>& ring) {
  std::vector<double> radius;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (!p.is_void[i]) radius.push_back(std::hypot(p.x[i], p.y[i]));
  std::vector<double> sum(kRings, 0.0);
  std::vector<int> count(kRings, 0);
  for (std::size_t k = 0; k < radius.size(); ++k) {
    sum[ring[k]] += radius[k];
    ++count[ring[k]];
  }
  double squares = 0.0;
  for (std::size_t k = 0; k < radius.size(); ++k) {
    const double deviation = 100.0 * (radius[k] / (sum[ring[k]] / count[ring[k]]) - 1.0);
    squares += deviation * deviation;
  }
  return std::sqrt(squares / static_cast<double>(radius.size()));
}

struct ShellAtStop {
  double stop_time = 0.0, inner = 0.0, outer = 0.0, sigma = 0.0;
  double surface_volume_error = 0.0;  // the largest over the run (the paper: < 1 % throughout)
  double initial_inner = 0.0, initial_outer = 0.0;  // the surfaces' radii at the start
  double initial_kinetic_energy = 0.0, initial_energy = 0.0, energy_change = 0.0;
};

// The reduced shell in a box of side `box`, run until 99.9 % of its kinetic energy is
// dissipated (the paper's stopping time).
ShellAtStop collapse_shell(double box) {
  RunControl run;
  run.end_time = 1.0;
  run.cfl = 0.4;                // section 4.2.1
  run.mesh_rebuild_every = 10;  // section 4.2.1
  const Particles initial = shell_and_void(box);
  std::vector<int> ring;
  const double dr = (kOuter - kInner) / kRings;
  for (std::size_t i = 0; i < initial.size(); ++i)
    if (!initial.is_void[i])
      ring.push_back(static_cast<int>((std::hypot(initial.x[i], initial.y[i]) - kInner) / dr));
  Simulation sim(Domain{0.0, box, 0.0, box}, beryllium_and_void(), initial, run);
  ShellAtStop out;
  out.initial_inner = surface_radius(sim, true);
  out.initial_outer = surface_radius(sim, false);
  const Totals start = compute_totals(sim.particles());
  while (sim.time() < 200e-6) {
    sim.step(1e30);
    out.surface_volume_error = std::max(out.surface_volume_error,
                                        largest_surface_volume_error(sim.mesh(), sim.coordinates(), sim.particles()));
    if (compute_totals(sim.particles()).kinetic_energy < 1e-3 * start.kinetic_energy) {
      out.stop_time = sim.time();
      break;
    }
  }
  out.inner = surface_radius(sim, true);
  out.outer = surface_radius(sim, false);
  out.sigma = symmetry_sigma(sim.particles(), ring);
  out.initial_kinetic_energy = start.kinetic_energy;
  out.initial_energy = start.total_energy;
  out.energy_change = compute_totals(sim.particles()).total_energy - start.total_energy;
  return out;
}

TEST(ShellCollapse, InnerSurfaceStopsAtTheAnalyticRadius) {
  const ShellAtStop shell = collapse_shell(kBox);
  // The rings give the shell's radii: the surface polygons' vertices lie on R / cos(dtheta/2).
  const double polygon = 1.0 / std::cos(0.5 * 2.0 * M_PI / kPerRing);
  EXPECT_NEAR(shell.initial_inner, kInner * polygon, 1e-4 * kInner);
  EXPECT_NEAR(shell.initial_outer, kOuter * polygon, 1e-4 * kOuter);
  RecordProperty("initial_kinetic_energy_J_per_m", std::to_string(shell.initial_kinetic_energy));
  RecordProperty("stop_time_us", std::to_string(shell.stop_time * 1e6));
  RecordProperty("inner_stop_radius_mm", std::to_string(shell.inner * 1e3));
  RecordProperty("outer_stop_radius_mm", std::to_string(shell.outer * 1e3));
  RecordProperty("sigma_percent", std::to_string(shell.sigma));
  RecordProperty("energy_change_relative", std::to_string(shell.energy_change / shell.initial_energy));
  RecordProperty("largest_surface_volume_error", std::to_string(shell.surface_volume_error));
  ASSERT_GT(shell.stop_time, 0.0) << "the shell did not stop by 200 us";
  EXPECT_LT(shell.surface_volume_error, 0.01);
  // Within 0.2 % of the theory, and circumferentially symmetric to the paper's level (eq. 57;
  // Table V 0.030 %). Observed: inner +0.003 %, outer +0.03 %, sigma 0.0015 %; with every
  // velocity component limited (the smooth ones too) they were +0.86 %, +0.53 % and 0.51 %
  // (docs/method.md, "Reconstruction and limiting").
  EXPECT_NEAR(shell.inner, kStopInner, 0.002 * kStopInner);
  EXPECT_NEAR(shell.outer, kStopOuter, 0.002 * kStopOuter);
  EXPECT_LT(shell.sigma, 0.03);
  EXPECT_NEAR(shell.energy_change, 0.0, 1e-10 * shell.initial_energy);
}

// Issue: the answers must not depend on the box. The void beyond the shell carries nothing to
// it (kinematic void: no pressure, no flux), so doubling the box may move sigma and the radii
// only by the void's own rearrangement near the outer surface: less than 0.01 % (of the radii,
// and in sigma's own units, % points).
TEST(ShellCollapse, DoublingTheBoxMovesNeitherTheRadiiNorTheSymmetry) {
  const ShellAtStop small = collapse_shell(kBox), large = collapse_shell(2.0 * kBox);
  for (const auto& [box, shell] : {std::pair{kBox, small}, std::pair{2.0 * kBox, large}})
    std::printf("box %.3f m: stop %.3f us, inner %.5f mm, outer %.5f mm, sigma %.5f %%\n", box,
                shell.stop_time * 1e6, shell.inner * 1e3, shell.outer * 1e3, shell.sigma);
  ASSERT_GT(small.stop_time, 0.0);
  ASSERT_GT(large.stop_time, 0.0);
  EXPECT_NEAR(large.inner, small.inner, 1e-4 * small.inner);
  EXPECT_NEAR(large.outer, small.outer, 1e-4 * small.outer);
  EXPECT_NEAR(large.sigma, small.sigma, 0.01);
}

}  // namespace
}  // namespace tessera
