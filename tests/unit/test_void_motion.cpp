// The kinematic void's velocity beside material (solver/void_motion.hpp).
#include <gtest/gtest.h>

#include "tessera/mesh/coordinates.hpp"
#include "tessera/mesh/voronoi_builder.hpp"
#include "tessera/solver/void_motion.hpp"

namespace tessera {
namespace {

TEST(KinematicVoid, MatchesEachMaterialFacesNormalVelocity) {
  // A void particle at the centre of a 3 x 3 square lattice, material to its right moving at
  // (1, 5) and above it at (-3, 2), void elsewhere; every material cell holds its mass
  // (no area error, so no pull). The void's velocity matches each material face's normal
  // velocity, w . (1, 0) = 1 and w . (0, 1) = 2, in least squares with the pull toward the
  // faces' mean velocity (-1, 3.5) of weight alpha = 0.1 per face length:
  //   (1 + 0.2) w = (1, 2) + 0.2 (-1, 3.5)  ->  w = (2/3, 2.25).
  // The mean alone, (-1, 3.5), would move the void into the material on its right and leave
  // the material above behind.
  const Domain box{0.0, 3.0, 0.0, 3.0};
  Particles p;
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) {
      const bool right = i == 2 && j == 1, above = i == 1 && j == 2;
      const double u = right ? 1.0 : above ? -3.0 : 0.0, v = right ? 5.0 : above ? 2.0 : 0.0;
      p.add(i + 0.5, j + 0.5, u, v, 1.0, 1.0, 0.0, 0, !(right || above));
    }
  Mesh mesh;
  PointPositions points;
  build_voronoi_mesh(p, box, mesh, points);
  for (std::size_t i = 0; i < p.size(); ++i) p.mass[i] = p.density[i] * mesh.cell_area[i];
  KinematicVoid().update_velocities(1e-3, mesh, points, PlanarCoordinates(), {}, p);
  const int centre = 4;
  EXPECT_NEAR(p.u[centre], 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(p.v[centre], 2.25, 1e-12);
  EXPECT_EQ(p.u[5], 1.0);  // the material is left as it was
  EXPECT_EQ(p.v[7], 2.0);
}

// A material particle at the centre of a 3 x 3 square lattice of void, its cell far larger
// than its m / rho = 0.09 (size 0.3), the void particle on its right moved in to `gap`. The
// cell draws that void particle in (V_ERR > 0), but no nearer than half the cell's size, 0.15:
// alone beside the material, the void follows the face's normal velocity, so its velocity is
// -(gap - 0.15) / dt along x (pushed back out when it is already nearer).
double void_velocity_beside_a_large_cell(double gap, double dt) {
  const Domain box{0.0, 3.0, 0.0, 3.0};
  Particles p;
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) {
      const bool centre = i == 1 && j == 1;
      const double x = (i == 2 && j == 1) ? 1.5 + gap : i + 0.5;
      p.add(x, j + 0.5, 0.0, 0.0, centre ? 0.09 : 1.0, 1.0, 0.0, 0, !centre);
    }
  Mesh mesh;
  PointPositions points;
  build_voronoi_mesh(p, box, mesh, points);
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.is_void[i]) p.mass[i] = p.density[i] * mesh.cell_area[i];
  KinematicVoid().update_velocities(dt, mesh, points, PlanarCoordinates(), {}, p);
  EXPECT_NEAR(p.v[5], 0.0, 1e-9);
  return p.u[5];
}

TEST(KinematicVoid, StopsHalfTheMaterialCellsSizeShortOfItsParticle) {
  const double dt = 1e-3;
  // Uncapped, the pull would be 0.4 x 0.49 / 3.16 = 0.062 per step, past the particle's
  // standoff; it stops at 0.15 from the material particle.
  EXPECT_NEAR(void_velocity_beside_a_large_cell(0.16, dt), -0.01 / dt, 1e-9);
  EXPECT_NEAR(void_velocity_beside_a_large_cell(0.10, dt), 0.05 / dt, 1e-9);
  // Far out the standoff leaves the pull alone: a fifth of the error, shared along the
  // cell's faces with void, 0.2 x 2 x excess / S_void (face at 1.5 + 0.35, 1 x 0.85 cell).
  const double excess = 0.85 - 0.09, void_faces = 2.0 * (1.0 + 0.85);
  EXPECT_NEAR(void_velocity_beside_a_large_cell(0.70, dt), -0.4 * excess / void_faces / dt, 1e-9);
}

}  // namespace
}  // namespace tessera
