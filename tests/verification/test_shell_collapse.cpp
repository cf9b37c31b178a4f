// The paper's first problem (section 4.2): a thick cylindrical beryllium shell (R0 = 80 mm,
// R1 = 100 mm; Osborne EOS, elastic-perfectly plastic) collapsing in vacuum from the radial
// velocity u_r = u0 R0 / r (eq. 55). With u0 = 417.1 m/s the incompressible analysis of the
// Appendix (Table II) stops the inner surface at r0' = 50 mm, the outer at r1' = 78.10 mm.
// Reduced resolution (10 rings x 128 around, a quarter of the shell between two mirror
// walls), so the run fits in the test suite; the paper's Table III is at 20 x 256.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "tessera/diagnostics/totals.hpp"
#include "tessera/diagnostics/volume_error.hpp"
#include "tessera/eos/osborne.hpp"
#include "tessera/eos/stiffened_gas.hpp"
#include "tessera/solver/simulation.hpp"

namespace tessera {
namespace {

constexpr double kInner = 0.080, kOuter = 0.100, kBox = 0.110;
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
Particles shell_and_void() {
  Particles p;
  const double dr = (kOuter - kInner) / kRings;
  const double quarter = 0.5 * M_PI;
  auto ring = [&](double r, int n, bool shell) {
    for (int j = 0; j < n; ++j) {
      const double theta = (j + 0.5) * quarter / n;
      const double x = r * std::cos(theta), y = r * std::sin(theta);
      if (x >= kBox || y >= kBox) continue;
      const double u = shell ? -kU0 * kInner / r : 0.0;  // eq. (55), inwards
      p.add(x, y, u * std::cos(theta), u * std::sin(theta), 0.0, shell ? 1845.0 : 2785.0, 0.0,
            shell ? 0 : 1, !shell);
    }
  };
  auto around = [&](double r) { return std::max(1, static_cast<int>(std::lround(quarter * r / dr))); };
  for (double r = kInner - 0.5 * dr; r > 0.0; r -= dr) ring(r, r > kInner - 3 * dr ? kPerRing / 4 : around(r), false);
  for (int i = 0; i < kRings; ++i) ring(kInner + (i + 0.5) * dr, kPerRing / 4, true);
  for (double r = kOuter + 0.5 * dr; r < std::sqrt(2.0) * kBox + dr; r += dr)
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

TEST(ShellCollapse, InnerSurfaceStopsAtTheAnalyticRadius) {
  RunControl run;
  run.end_time = 1.0;
  run.cfl = 0.4;                // section 4.2.1
  run.mesh_rebuild_every = 10;  // section 4.2.1
  run.void_control.gain = 20.0;
  run.void_control.flow_time = 128e-6;  // eq. (49): the stopping time
  Simulation sim(Domain{0.0, kBox, 0.0, kBox}, beryllium_and_void(), shell_and_void(), run);
  // The rings give the shell's radii: the surface polygons' vertices lie on R / cos(dtheta/2).
  const double polygon = 1.0 / std::cos(0.5 * 2.0 * M_PI / kPerRing);
  EXPECT_NEAR(surface_radius(sim, true), kInner * polygon, 1e-4 * kInner);
  EXPECT_NEAR(surface_radius(sim, false), kOuter * polygon, 1e-4 * kOuter);
  const Totals start = compute_totals(sim.particles());
  // Run until 99.9 % of the kinetic energy is dissipated (the paper's stopping time).
  double stop_time = 0.0;
  double surface_volume_error = 0.0;  // the largest over the run (the paper: < 1 % throughout)
  while (sim.time() < 200e-6) {
    sim.step(1e30);
    surface_volume_error = std::max(surface_volume_error,
                                    largest_surface_volume_error(sim.mesh(), sim.particles()));
    if (compute_totals(sim.particles()).kinetic_energy < 1e-3 * start.kinetic_energy) {
      stop_time = sim.time();
      break;
    }
  }
  const double inner = surface_radius(sim, true), outer = surface_radius(sim, false);
  const Totals end = compute_totals(sim.particles());
  RecordProperty("initial_kinetic_energy_J_per_m", std::to_string(start.kinetic_energy));
  RecordProperty("stop_time_us", std::to_string(stop_time * 1e6));
  RecordProperty("inner_stop_radius_mm", std::to_string(inner * 1e3));
  RecordProperty("outer_stop_radius_mm", std::to_string(outer * 1e3));
  RecordProperty("energy_change_relative",
                 std::to_string((end.total_energy - start.total_energy) / start.total_energy));
  RecordProperty("largest_surface_volume_error", std::to_string(surface_volume_error));
  ASSERT_GT(stop_time, 0.0) << "the shell did not stop by 200 us";
  EXPECT_LT(surface_volume_error, 0.01);
  EXPECT_NEAR(inner, kStopInner, 0.02 * kStopInner);
  EXPECT_NEAR(outer, kStopOuter, 0.02 * kStopOuter);
  EXPECT_NEAR(end.total_energy, start.total_energy, 1e-10 * start.total_energy);
}

}  // namespace
}  // namespace tessera
