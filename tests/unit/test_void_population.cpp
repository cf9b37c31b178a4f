// Which void cells are split (solver/void_population.hpp, docs/method.md "Void particles"): one
// opened up, larger than split_ratio times its reference and than split_ratio / 2 times its void
// neighbours' mean area, is; a fine void cell carried into coarse void, large against its own
// small reference but no larger than its neighbours, is not (its copies would keep that small
// reference and the fine void would spread through the coarse).
#include <gtest/gtest.h>

#include <cmath>

#include "tessera/mesh/coordinates.hpp"
#include "tessera/mesh/voronoi_builder.hpp"
#include "tessera/solver/void_population.hpp"

namespace tessera {
namespace {

constexpr double kRho = 1.0;

// A square void lattice of unit spacing over the 12 x 12 box, each particle of mass kRho (its
// reference area, m / rho, is 1), but for the particles listed in `skip`; then `extra`, one more
// void particle at (x, y) with reference area `reference`.
Particles void_lattice(std::initializer_list<std::pair<int, int>> skip, double x, double y,
                       double reference) {
  Particles p;
  for (int j = 0; j < 12; ++j)
    for (int i = 0; i < 12; ++i) {
      bool skipped = false;
      for (const auto& [si, sj] : skip) skipped = skipped || (si == i && sj == j);
      if (!skipped) p.add(i + 0.5, j + 0.5, 0.0, 0.0, kRho, kRho, 0.0, 0, true);
    }
  p.add(x, y, 0.0, 0.0, kRho * reference, kRho, 0.0, 0, true);
  return p;
}

VoidPopulationChange adjust(Particles& p) {
  const Domain box{0.0, 12.0, 0.0, 12.0};
  Mesh mesh;
  PointPositions points;
  VoronoiMeshBuilder().build(p, box, mesh, points);
  VoidPopulation population;
  return population.adjust(mesh, points, PlanarCoordinates(), VoidControl{}, p);
}

// A fine void particle (reference 0.01) in place of one of the coarse lattice: its cell, about
// 1, is 100 times its reference but no larger than its neighbours': it is not split (nor is any
// coarse cell, each at its own reference).
TEST(VoidPopulation, FineVoidAmongCoarseVoidIsNotSplit) {
  Particles p = void_lattice({{5, 5}}, 5.5, 5.5, 0.01);
  const VoidPopulationChange change = adjust(p);
  EXPECT_EQ(change.added, 0);
  EXPECT_EQ(change.removed, 0);
}

// A void cell opened up: the particle alone in a 3 x 3 hole of the lattice has a 2 x 2 cell,
// 5 times its reference of 0.8 and over twice its neighbours' (those on the hole's rim reach
// halfway to it: about 1.5): it is split in two, the new particle a copy of it.
TEST(VoidPopulation, VoidOpenedUpAmongItsNeighboursIsSplit) {
  Particles p = void_lattice({{4, 4}, {5, 4}, {6, 4}, {4, 5}, {5, 5}, {6, 5}, {4, 6}, {5, 6}, {6, 6}},
                             5.5, 5.5, 0.8);
  const std::size_t before = p.size();
  const VoidPopulationChange change = adjust(p);
  EXPECT_EQ(change.added, 1);
  EXPECT_EQ(change.removed, 0);
  ASSERT_EQ(p.size(), before + 1);
  EXPECT_EQ(p.mass.back(), 0.8 * kRho);
}

}  // namespace
}  // namespace tessera
