// An impact the paper does not run: section 4.4's aluminium projectile striking the plate at
// 30 degrees from the normal (3.1 km/s, so 2,685 m/s into the plate and 1,550 m/s along it),
// at half the paper's resolution in the projectile (region[5]), the void lined up with it
// (region[3]) and the plate (region[4]), to 1.5 us. The projectile's side rakes along the
// plate, so the interface, the void squeezed out of the closing wedge (now asymmetric) and the
// ejecta have no symmetry to lean on.
//
// Nothing touches a wall by then, so the materials form a closed system (the void admitted at
// the left wall is not in the totals): their mass, momentum and total energy stay at their
// initial values, and, because eq. (45) moves every particle with the trapezoidal mean of its
// velocities, x^{n+1} = x^n + dt (u^n + u^{n+1}) / 2, the centre of mass moves at exactly
// P / M: sum m x advances by dt (P^n + P^{n+1}) / 2 = dt P each step.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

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

TEST(ObliqueImpact, ReachesItsEndAndTheMaterialsMoveAsOneClosedSystem) {
  const double speed = 3100.0, angle = M_PI / 6.0, t_end = 1.5e-6;
  const double u0 = speed * std::cos(angle), v0 = speed * std::sin(angle);
  const Problem problem = load_deck(
      std::string(TESSERA_SOURCE_DIR) + "/examples/hv_impact_al.toml",
      {"region[5].velocity=[" + std::to_string(u0) + "," + std::to_string(v0) + "]",
       "region[5].spacing=0.000264", "region[3].spacing=0.000264", "region[4].spacing=0.0004"});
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
  const double momentum = std::hypot(start.momentum_x, start.momentum_y);
  EXPECT_EQ(end.mass, start.mass);
  EXPECT_NEAR(end.momentum_x, start.momentum_x, 1e-12 * momentum);
  EXPECT_NEAR(end.momentum_y, start.momentum_y, 1e-12 * momentum);
  EXPECT_NEAR(end.total_energy, start.total_energy, 1e-12 * start.total_energy);
  // The centre of mass: about 1.2 mm along x and 0.7 mm along y in 1.5 us, to round-off of
  // the positions (1e-12 of the 60 mm box).
  const double t = sim.time();
  EXPECT_NEAR(c1.x - c0.x, start.momentum_x / start.mass * t, 1e-12 * 0.06);
  EXPECT_NEAR(c1.y - c0.y, start.momentum_y / start.mass * t, 1e-12 * 0.06);
}

}  // namespace
}  // namespace tessera
