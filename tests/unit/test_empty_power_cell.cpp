// A power cell left empty (mesh/delaunay_triangulation.hpp): a particle whose weight is so far
// below its neighbours' that every face of its cell lies behind it. The build throws
// EmptyPowerCell naming that particle and the corners of the triangle that hides it, so that
// the caller resets only those weights (solver/simulation.cpp, docs/method.md "Cell volumes
// follow m / rho").
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "tessera/mesh/delaunay_triangulation.hpp"
#include "tessera/mesh/voronoi_builder.hpp"

namespace tessera {
namespace {

// A 10 x 10 square lattice of unit spacing, every weight 0.01 but particle 44's.
Particles weighted_lattice(double weight_44) {
  Particles p;
  for (int j = 0; j < 10; ++j)
    for (int i = 0; i < 10; ++i) p.add(i + 0.5, j + 0.5, 0.0, 0.0, 1.0, 1.0, 0.0, 0, false);
  std::fill(p.power_weight.begin(), p.power_weight.end(), 0.01);
  p.power_weight[44] = weight_44;
  return p;
}

TEST(EmptyPowerCell, NamesTheHiddenParticleAndThoseThatHideIt) {
  const Domain box{0.0, 10.0, 0.0, 10.0};
  Mesh mesh;
  PointPositions points;
  // Its faces with its four nearest neighbours lie (1 + w_44 - 0.01) / 2 from it along their
  // joins: behind it for w_44 below -0.99.
  Particles p = weighted_lattice(-1.5);
  std::vector<int> named;
  try {
    VoronoiMeshBuilder().build(p, box, mesh, points);
  } catch (const EmptyPowerCell& empty) {
    named = empty.points;
  }
  ASSERT_FALSE(named.empty()) << "the build did not find the empty power cell";
  EXPECT_NE(std::find(named.begin(), named.end(), 44), named.end());
  for (const int q : named) {
    const int s = mesh.particle_of(q);
    EXPECT_LE(std::hypot(p.x[s] - p.x[44], p.y[s] - p.y[44]), std::sqrt(2.0) + 1e-12) << q;
  }
  // With those weights back to 0 the build succeeds, every cell present.
  for (const int q : named) p.power_weight[mesh.particle_of(q)] = 0.0;
  VoronoiMeshBuilder().build(p, box, mesh, points);
  EXPECT_EQ(mesh.n_cells, 100u);
  for (std::size_t c = 0; c < mesh.n_cells; ++c) EXPECT_GT(mesh.cell_area[c], 0.0) << c;
  // A weight just short of emptying the cell leaves it.
  Particles q = weighted_lattice(-0.9);
  EXPECT_NO_THROW(VoronoiMeshBuilder().build(q, box, mesh, points));
}

// The same when the cell empties in a repair of the last triangulation: the new particle is
// inserted into it, hidden at once, and must be named by its own index (it had none before it
// was named: the reset wrote to whatever particle the garbage index held).
TEST(EmptyPowerCell, AParticleHiddenAsTheRepairInsertsItIsNamed) {
  const Domain box{0.0, 10.0, 0.0, 10.0};
  Mesh mesh;
  PointPositions points;
  VoronoiMeshBuilder kept;
  Particles p = weighted_lattice(0.01);
  kept.build(p, box, mesh, points);
  p.add(4.6, 4.4, 0.0, 0.0, 1.0, 1.0, 0.0, 0, false);  // index 100, weight below -0.99
  p.power_weight.back() = -2.0;
  std::vector<int> named;
  try {
    kept.build(p, box, mesh, points);
  } catch (const EmptyPowerCell& empty) {
    named = empty.points;
  }
  ASSERT_FALSE(named.empty()) << "the repair did not find the empty power cell";
  EXPECT_NE(std::find(named.begin(), named.end(), 100), named.end());
  for (const int q : named) {
    ASSERT_GE(q, 0);
    ASSERT_LT(static_cast<std::size_t>(q), mesh.n_points());
  }
}

}  // namespace
}  // namespace tessera
