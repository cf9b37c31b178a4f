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

}  // namespace
}  // namespace tessera
