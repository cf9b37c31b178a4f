// Mesh rebuilds that repair the last Delaunay triangulation (mesh/delaunay_triangulation.hpp,
// docs/method.md "Mesh rebuilds"): the mesh they give must be the fresh build's, bit for bit,
// cell by cell, whatever the motion (smooth, turning triangles over, ghosts coming and going,
// co-circular lattices, periodic seams, particles added and removed), and a new set of particles
// is built afresh.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "tessera/mesh/geometry.hpp"
#include "tessera/mesh/voronoi_builder.hpp"
#include "jittered_lattice.hpp"

namespace tessera {
namespace {

using testing_mesh::jittered_lattice;

// Every array of the two meshes and point sets, element by element.
void expect_identical(const Mesh& a, const PointPositions& pa, const Mesh& b, const PointPositions& pb) {
  ASSERT_EQ(a.n_cells, b.n_cells);
  EXPECT_EQ(a.ghost_source, b.ghost_source);
  EXPECT_EQ(a.ghost_boundary, b.ghost_boundary);
  EXPECT_EQ(a.cell_face_offset, b.cell_face_offset);
  EXPECT_EQ(a.cell_faces, b.cell_faces);
  EXPECT_EQ(a.cell_touches_ghost, b.cell_touches_ghost);
  EXPECT_EQ(a.face_left, b.face_left);
  EXPECT_EQ(a.face_right, b.face_right);
  EXPECT_EQ(a.face_vertex_a, b.face_vertex_a);
  EXPECT_EQ(a.face_vertex_b, b.face_vertex_b);
  EXPECT_EQ(a.face_length, b.face_length);
  EXPECT_EQ(a.face_normal_x, b.face_normal_x);
  EXPECT_EQ(a.cell_area, b.cell_area);
  EXPECT_EQ(a.vertex_x, b.vertex_x);
  EXPECT_EQ(a.vertex_y, b.vertex_y);
  EXPECT_EQ(a.vertex_point, b.vertex_point);
  EXPECT_EQ(a.vertex_weight, b.vertex_weight);
  EXPECT_EQ(pa.x, pb.x);
  EXPECT_EQ(pa.y, pb.y);
}

// Builds `p`, moves it by `move` and builds again with the same builder (repaired when
// `expect_repair`) and with a new one (fresh): the two must be the same.
template <class Move>
void check_repair(Particles p, const Domain& d, Move move, bool expect_repair, int rounds = 3) {
  VoronoiMeshBuilder kept;
  Mesh mesh;
  PointPositions points;
  kept.build(p, d, mesh, points);
  EXPECT_FALSE(kept.last_build_repaired());
  for (int round = 0; round < rounds; ++round) {
    move(p, round);
    kept.build(p, d, mesh, points);
    EXPECT_EQ(kept.last_build_repaired(), expect_repair) << "round " << round;
    Mesh fresh_mesh;
    PointPositions fresh_points;
    VoronoiMeshBuilder().build(p, d, fresh_mesh, fresh_points);
    expect_identical(mesh, points, fresh_mesh, fresh_points);
  }
}

const Domain kBox{0.0, 1.0, 0.0, 0.8};

// A smooth swirl, a small fraction of the spacing per round: most of a run's rebuilds.
void swirl(Particles& p, int round) {
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double dx = p.x[i] - 0.5, dy = p.y[i] - 0.4;
    const double a = 0.004 * (round + 1) * std::exp(-8.0 * (dx * dx + dy * dy));
    p.x[i] = 0.5 + std::cos(a) * dx - std::sin(a) * dy;
    p.y[i] = 0.4 + std::sin(a) * dx + std::cos(a) * dy;
  }
}

TEST(MeshRepair, SmoothMotionOfAJitteredLatticeGivesTheFreshMesh) {
  check_repair(jittered_lattice(kBox, 50, 40, 0.25, 3), kBox, swirl, true);
}

TEST(MeshRepair, ChangingPowerWeightsGiveTheFreshPowerDiagram) {
  // The weights change with the motion (solver/volume_matching.hpp), within a tenth of the
  // squared spacing: the flips follow the power test, and the mesh is the fresh build's.
  const auto swirl_and_weigh = [](Particles& p, int round) {
    swirl(p, round);
    std::mt19937 rng(11 + round);
    std::uniform_real_distribution<double> weight(-0.1 * 0.02 * 0.02, 0.1 * 0.02 * 0.02);
    for (double& w : p.power_weight) w = weight(rng);
  };
  // Weighted from the first build (the first weighted build after an unweighted one is fresh:
  // it is the other triangulation).
  Particles jittered = jittered_lattice(kBox, 50, 40, 0.25, 3);
  swirl_and_weigh(jittered, -1);
  check_repair(jittered, kBox, swirl_and_weigh, true);
  // On an exact square lattice, weights on part of it only: the co-circular ties elsewhere.
  const auto weigh_a_patch = [](Particles& p, int round) {
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.x[i] < 0.3 && p.y[i] < 0.3) p.power_weight[i] = 1e-5 * (round + 2) * p.x[i];
  };
  Particles square = jittered_lattice(kBox, 50, 40, 0.0, 3);
  weigh_a_patch(square, -1);
  check_repair(square, kBox, weigh_a_patch, true);
}

TEST(MeshRepair, ExactSquareLatticeWithPartOfItMovingGivesTheFreshMesh) {
  // Co-circular cells everywhere: the ties are CGAL's symbolic perturbation, the same both ways.
  check_repair(jittered_lattice(kBox, 50, 40, 0.0, 0), kBox,
               [](Particles& p, int round) {
                 for (std::size_t i = 0; i < p.size(); ++i)
                   if (p.x[i] > 0.6) p.y[i] += 0.0013 * (round + 1) * (p.x[i] - 0.6);
               },
               true);
}

TEST(MeshRepair, ExactSquareLatticeCompressedAlongAnAxisGivesTheFreshMesh) {
  // Part of the lattice compressed in x, more each round (a planar shock's lattice): its squares
  // become rectangles, still exactly co-circular, whose edges the repair does not test again
  // (DelaunayTriangulation: the same corners of an axis-aligned rectangle as before).
  check_repair(jittered_lattice(kBox, 50, 40, 0.0, 0), kBox,
               [](Particles& p, int round) {
                 for (std::size_t i = 0; i < p.size(); ++i)
                   if (p.x[i] > 0.6) p.x[i] = 0.6 + (p.x[i] - 0.6) * (1.0 - 0.02 * (round + 1));
               },
               true);
}

TEST(MeshRepair, ChainsOfFlipsInThreadsGiveTheFreshMesh) {
  // A square lattice sheared by a wave: nearly every square's two diagonals trade places, in
  // chains of neighbouring edges, which the repair flips in rounds in threads (docs/method.md,
  // "Mesh rebuilds"); on one, two and three threads the mesh must be the fresh build's.
  const Particles square = jittered_lattice(kBox, 50, 40, 0.0, 0);
  for (const int threads : {1, 2, 3}) {
    omp_set_num_threads(threads);
    check_repair(square, kBox,
                 [](Particles& p, int round) {
                   for (std::size_t i = 0; i < p.size(); ++i)
                     p.x[i] += 0.0004 * (round % 2 == 0 ? 1.0 : -2.0) * std::sin(9.0 * p.y[i]);
                 },
                 true, 4);
  }
  omp_set_num_threads(1);
}

TEST(MeshRepair, TrianglesTurnedOverByTheMotionAreHandledOneByOne) {
  // Random nudges of 8 % of the spacing turn some of the jittered lattice's thin triangles over.
  check_repair(jittered_lattice(kBox, 50, 40, 0.25, 5), kBox,
               [](Particles& p, int round) {
                 std::mt19937 rng(100 + round);
                 std::uniform_real_distribution<double> nudge(-0.0016, 0.0016);
                 for (std::size_t i = 0; i < p.size(); ++i) {
                   p.x[i] += nudge(rng);
                   p.y[i] += nudge(rng);
                 }
               },
               true);
}

TEST(MeshRepair, AMotionThatTurnsTooManyTrianglesOverIsBuiltAfresh) {
  // Nudges of 40 % of the spacing: far more than 5 % of the points would have to be held.
  check_repair(jittered_lattice(kBox, 50, 40, 0.25, 6), kBox,
               [](Particles& p, int round) {
                 std::mt19937 rng(200 + round);
                 std::uniform_real_distribution<double> nudge(-0.008, 0.008);
                 for (std::size_t i = 0; i < p.size(); ++i) {
                   p.x[i] = std::clamp(p.x[i] + nudge(rng), 1e-4, 1.0 - 1e-4);
                   p.y[i] = std::clamp(p.y[i] + nudge(rng), 1e-4, 0.8 - 1e-4);
                 }
               },
               false);
}

TEST(MeshRepair, GhostsComingAndGoingAtTheWallsGiveTheFreshMesh) {
  // A shear along the walls carries particles into and out of the ghost band.
  check_repair(jittered_lattice(kBox, 50, 40, 0.2, 9), kBox,
               [](Particles& p, int) {
                 for (std::size_t i = 0; i < p.size(); ++i) {
                   p.x[i] += 0.004 * std::sin(6.0 * p.y[i]);
                   p.x[i] = std::clamp(p.x[i], 1e-4, 1.0 - 1e-4);
                 }
               },
               true, 6);
}

TEST(MeshRepair, PeriodicSeamGivesTheFreshMesh) {
  Domain d = kBox;
  d.boundary[static_cast<int>(Side::x_min)] = BoundaryKind::periodic;
  d.boundary[static_cast<int>(Side::x_max)] = BoundaryKind::periodic;
  check_repair(jittered_lattice(d, 50, 40, 0.2, 4), d,
               [&](Particles& p, int) {
                 for (std::size_t i = 0; i < p.size(); ++i) {
                   p.x[i] += 0.003;
                   d.wrap(p.x[i], p.y[i]);
                 }
               },
               true);
}

TEST(MeshRepair, ParticlesAddedAndRemovedGiveTheFreshMesh) {
  // As the void population changes (solver/void_population.hpp): a new void particle appended,
  // and particles removed from the middle of the arrays, so every later index (and the keys of
  // its ghosts) shifts down while the ids stay.
  check_repair(jittered_lattice(kBox, 30, 20, 0.2, 1), kBox,
               [](Particles& p, int round) {
                 p.add(0.31 + 0.1 * round, 0.4001, 0, 0, 1, 1, 1, 0, true);
                 for (const std::size_t gone : {std::size_t{17} + 40 * round, std::size_t{5}}) {
                   for (std::size_t i = gone; i + 1 < p.size(); ++i) p.move_particle(i + 1, i);
                   p.resize(p.size() - 1);
                 }
                 swirl(p, round);
               },
               true, 4);
}

TEST(MeshRepair, ANewSetOfParticlesIsBuiltAfresh) {
  check_repair(jittered_lattice(kBox, 30, 20, 0.2, 1), kBox,
               [](Particles& p, int) {
                 for (std::size_t i = 0; i < p.size(); ++i) p.id[i] += static_cast<long>(p.size());
               },
               false);
}

}  // namespace
}  // namespace tessera
