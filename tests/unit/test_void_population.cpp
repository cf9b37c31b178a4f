// Which void cells are split (solver/void_population.hpp, docs/method.md "Void particles"): one
// opened up, larger than split_ratio times its reference and than split_ratio / 2 times its void
// neighbours' mean area, is; a fine void cell carried into coarse void, large against its own
// small reference but no larger than its neighbours, is not (its copies would keep that small
// reference and the fine void would spread through the coarse).
#include <gtest/gtest.h>

#include <algorithm>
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

// Material below y = 6 and void above, on the unit lattice of the 12 x 12 box, each particle
// holding its lattice cell (m / rho = 1), but the void particle above the surface cell at
// (5.5, 5.5) missing, so that cell reaches up into the gap (area 1.25), and that cell
// compressed to m / rho = 0.6: its area is 2.08 times its m / rho.
constexpr int kGapCell = 5 * 12 + 5;
constexpr double kGapCellVolume = 0.6;
Particles surface_with_a_gap() {
  Particles p;
  for (int j = 0; j < 12; ++j)
    for (int i = 0; i < 12; ++i)
      if (!(i == 5 && j == 6)) p.add(i + 0.5, j + 0.5, 0.0, 0.0, kRho, kRho, 0.0, 0, j >= 6);
  p.mass[kGapCell] = kRho * kGapCellVolume;
  return p;
}

struct BuiltMesh {
  Mesh mesh;
  PointPositions points;
};
BuiltMesh build(const Particles& p) {
  BuiltMesh built;
  VoronoiMeshBuilder().build(p, Domain{0.0, 12.0, 0.0, 12.0}, built.mesh, built.points);
  return built;
}

TEST(VoidPopulation, ASurfaceCellFarLargerThanItsMassFillsWithVoid) {
  Particles p = surface_with_a_gap();
  const int cell = kGapCell;
  BuiltMesh before = build(p);
  const double area_before = before.mesh.cell_area[cell];
  ASSERT_NEAR(area_before, 1.25, 1e-12);  // V_ERR 108 % > fill_above = 0.5: it fills
  // The expected new void particle: on the join to the void neighbour across the cell's
  // longest face with void, where the bisector lies (A - m/rho) / S inside the present face
  // (weights 0: at D / 2), no nearer either particle than half the cell's size sqrt(m/rho).
  int face = -1;
  for (int k = before.mesh.cell_face_offset[cell]; k < before.mesh.cell_face_offset[cell + 1]; ++k) {
    const int f = before.mesh.cell_faces[k];
    if (!before.mesh.is_ghost_face(f) && p.is_void[before.mesh.neighbour_particle(f, cell)] &&
        (face < 0 || before.mesh.face_length[f] > before.mesh.face_length[face]))
      face = f;
  }
  ASSERT_GE(face, 0);
  const int gap_void = before.mesh.neighbour_particle(face, cell);
  const double dx = p.x[gap_void] - p.x[cell], dy = p.y[gap_void] - p.y[cell];
  const double d = std::hypot(dx, dy);
  const double standoff = 0.5 * std::sqrt(kGapCellVolume);
  const double along =
      std::max(standoff, d - 2.0 * (area_before - kGapCellVolume) / before.mesh.face_length[face]);
  ASSERT_LE(along, d - standoff);

  VoidPopulation population;
  const std::size_t n = p.size();
  const VoidPopulationChange change =
      population.adjust(before.mesh, before.points, PlanarCoordinates(), VoidControl{}, p);
  EXPECT_EQ(change.added, 1);
  EXPECT_EQ(change.removed, 0);
  ASSERT_EQ(p.size(), n + 1);
  EXPECT_NEAR(p.x.back(), p.x[cell] + along * dx / d, 1e-12);
  EXPECT_NEAR(p.y.back(), p.y[cell] + along * dy / d, 1e-12);
  EXPECT_EQ(p.is_void.back(), 1);
  // The cell then holds its mass far better: of its excess 0.65, less than a quarter is left
  // (0.155; the rest lies beyond the reach of one particle at the standoff).
  const BuiltMesh after = build(p);
  EXPECT_LT(std::abs(after.mesh.cell_area[cell] - kGapCellVolume), 0.25 * (area_before - kGapCellVolume));
}

TEST(VoidPopulation, NoFillBelowTheThresholdOrWhenOff) {
  Particles p = surface_with_a_gap();
  BuiltMesh before = build(p);
  const double error = before.mesh.cell_area[kGapCell] / kGapCellVolume - 1.0;
  VoidControl control;
  control.fill_above = 1.01 * error;  // just above the cell's error
  Particles q = p;
  EXPECT_EQ(VoidPopulation().adjust(before.mesh, before.points, PlanarCoordinates(), control, q).added, 0);
  control.fill_above = 0.0;  // never
  q = p;
  EXPECT_EQ(VoidPopulation().adjust(before.mesh, before.points, PlanarCoordinates(), control, q).added, 0);
}

}  // namespace
}  // namespace tessera
