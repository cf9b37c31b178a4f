// Impacts the paper does not run: section 4.4's aluminium projectile striking the plate at
// other speeds and angles from the normal, at half the paper's resolution in the projectile
// (region[5]), the void lined up with it (region[3]) and the plate (region[4]), with the void
// admitted at the left wall at the impact speed, to 1.5 us:
//  - 3.1 km/s at 30 degrees (2,685 m/s into the plate and 1,550 m/s along it): the projectile's
//    side rakes along the plate, so the interface, the void squeezed out of the closing wedge
//    (now asymmetric) and the ejecta have no symmetry to lean on;
//  - 0.5 km/s at 60 degrees: a slow glancing blow, the projectile mostly sliding on the plate;
//  - 6 km/s at 45 degrees and 9 km/s square on (about 100 and 200 GPa at the contact, three
//    and six times the paper's): void crushed faster than the paper's case, ejecta faster, the
//    projectile's release to half its density behind the shock.
//
// Nothing touches a wall by then, so the materials form a closed system (the void admitted at
// the left wall is not in the totals): their mass, momentum and total energy stay at their
// initial values, and, because eq. (45) moves every particle with the trapezoidal mean of its
// velocities, x^{n+1} = x^n + dt (u^n + u^{n+1}) / 2, the centre of mass moves at exactly
// P / M: sum m x advances by dt (P^n + P^{n+1}) / 2 = dt P each step. The deck merges crowded
// particles of one material (docs/method.md, "Crowded material particles merge"): a merge keeps
// mass, momentum, total energy and the centre of mass, so all of this holds through them.
#include <gtest/gtest.h>

#include <cmath>
#include <ostream>
#include <string>

#include <fmt/format.h>

#include "tessera/diagnostics/totals.hpp"
#include "tessera/setup/deck.hpp"
#include "tessera/solver/simulation.hpp"

namespace tessera {
namespace {

struct CentreOfMass {
  double x = 0.0, y = 0.0, mass = 0.0;
};

CentreOfMass centre_of_mass(const Particles& p) {
  CentreOfMass c;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.is_void[i]) continue;
    c.x += p.mass[i] * p.x[i];
    c.y += p.mass[i] * p.y[i];
    c.mass += p.mass[i];
  }
  c.x /= c.mass;
  c.y /= c.mass;
  return c;
}

struct Impact {
  double speed;          // [m/s]
  double angle_degrees;  // from the plate's normal
};

void PrintTo(const Impact& impact, std::ostream* os) {
  *os << impact.speed << " m/s at " << impact.angle_degrees << " degrees";
}

class ImpactSpeeds : public ::testing::TestWithParam<Impact> {};

TEST_P(ImpactSpeeds, ReachesItsEndAndTheMaterialsMoveAsOneClosedSystem) {
  const double speed = GetParam().speed, angle = GetParam().angle_degrees * M_PI / 180.0;
  const double t_end = 1.5e-6;
  const double u0 = speed * std::cos(angle), v0 = speed * std::sin(angle);
  const Problem problem = load_deck(
      std::string(TESSERA_SOURCE_DIR) + "/examples/hv_impact_al.toml",
      {"region[5].velocity=[" + std::to_string(u0) + "," + std::to_string(v0) + "]",
       "inflow[0].speed=" + std::to_string(speed), "region[5].spacing=0.000264",
       "region[3].spacing=0.000264", "region[4].spacing=0.0004"});
  Simulation sim(problem.domain, problem.materials, problem.particles, problem.run);
  const Totals start = compute_totals(sim.particles());
  const CentreOfMass c0 = centre_of_mass(sim.particles());
  // Only the projectile moves at first: the materials' momentum is its mass times (u0, v0).
  ASSERT_NEAR(std::atan2(start.momentum_y, start.momentum_x), angle, 1e-6);
  while (sim.time() < t_end) sim.step(t_end - sim.time());  // throws if the run fails
  const Totals end = compute_totals(sim.particles());
  const CentreOfMass c1 = centre_of_mass(sim.particles());
  RecordProperty("steps", std::to_string(sim.step_count()));
  RecordProperty("void_removed", std::to_string(sim.void_removed()));
  RecordProperty("void_added", std::to_string(sim.void_added()));
  RecordProperty("particles_merged", std::to_string(sim.particles_merged()));
  const double momentum = std::hypot(start.momentum_x, start.momentum_y);
  // Exact but for the order of the sums where crowded particles merged (mesh.merge_closer_than).
  EXPECT_NEAR(end.mass, start.mass, 1e-14 * start.mass);
  EXPECT_NEAR(end.momentum_x, start.momentum_x, 1e-12 * momentum);
  EXPECT_NEAR(end.momentum_y, start.momentum_y, 1e-12 * momentum);
  EXPECT_NEAR(end.total_energy, start.total_energy, 1e-12 * start.total_energy);
  // The centre of mass (3.1 km/s at 30 degrees: about 1.2 mm along x and 0.7 mm along y in
  // 1.5 us), to round-off of the positions (1e-12 of the 60 mm box).
  const double t = sim.time();
  EXPECT_NEAR(c1.x - c0.x, start.momentum_x / start.mass * t, 1e-12 * 0.06);
  EXPECT_NEAR(c1.y - c0.y, start.momentum_y / start.mass * t, 1e-12 * 0.06);
}

INSTANTIATE_TEST_SUITE_P(SpeedsAndAngles, ImpactSpeeds,
                         ::testing::Values(Impact{3100.0, 30.0}, Impact{500.0, 60.0},
                                           Impact{6000.0, 45.0}, Impact{9000.0, 0.0}),
                         [](const auto& info) {
                           return fmt::format("u{:.0f}_at_{:.0f}_degrees", info.param.speed,
                                              info.param.angle_degrees);
                         });

}  // namespace
}  // namespace tessera
