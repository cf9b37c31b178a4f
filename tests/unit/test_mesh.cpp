// Voronoi mesh: closure, consistency and independence of particle order (docs/method.md, "Boundaries",
// "Degenerate lattices", "Vertex motion between rebuilds").
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <random>
#include <string>
#include <utility>

#include "tessera/mesh/geometry.hpp"
#include "tessera/mesh/vertex_motion.hpp"
#include "tessera/mesh/voronoi_builder.hpp"
#include "jittered_lattice.hpp"

namespace tessera {
namespace {

using testing_mesh::jittered_lattice;

Particles random_points(const Domain& d, int n, unsigned seed) {
  Particles p;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ux(d.x_min, d.x_max), uy(d.y_min, d.y_max);
  for (int i = 0; i < n; ++i) p.add(ux(rng), uy(rng), 0, 0, 1, 1, 1, 0, false);
  return p;
}

struct Built {
  Mesh mesh;
  PointPositions points;
};

Built build(const Particles& p, const Domain& d) {
  Built b;
  build_voronoi_mesh(p, d, b.mesh, b.points);
  return b;
}

void expect_consistent(const Built& b, const Domain& d) {
  const Mesh& m = b.mesh;
  // Areas sum to the box.
  double total = 0.0;
  for (double a : m.cell_area) {
    EXPECT_GT(a, 0.0);
    total += a;
  }
  EXPECT_NEAR(total, d.area(), 1e-12 * d.area());
  // Sum of S_k n_k (outward) vanishes for every cell: the polygon is closed.
  const double h = std::sqrt(d.area() / m.n_cells);
  for (std::size_t c = 0; c < m.n_cells; ++c) {
    double sx = 0.0, sy = 0.0;
    for (int k = m.cell_face_offset[c]; k < m.cell_face_offset[c + 1]; ++k) {
      const int f = m.cell_faces[k];
      const double s = m.outward_sign(f, static_cast<int>(c));
      sx += s * m.face_length[f] * m.face_normal_x[f];
      sy += s * m.face_length[f] * m.face_normal_y[f];
      EXPECT_GT(m.face_length[f], 1e-8 * h) << "degenerate face";
    }
    EXPECT_NEAR(sx, 0.0, 1e-13 * h);
    EXPECT_NEAR(sy, 0.0, 1e-13 * h);
  }
  // Every face appears in the face lists of its two cells (once each; walls once).
  std::vector<int> seen(m.n_faces(), 0);
  for (int f : m.cell_faces) ++seen[f];
  for (std::size_t f = 0; f < m.n_faces(); ++f) {
    EXPECT_EQ(seen[f], m.is_wall_face(f) ? 1 : 2);
    // Normal points from left to right.
    const int l = m.face_left[f], r = m.face_right[f];
    EXPECT_GT(m.face_normal_x[f] * (b.points.x[r] - b.points.x[l]) +
                  m.face_normal_y[f] * (b.points.y[r] - b.points.y[l]),
              0.0);
  }
  // Wall faces lie on a wall; their ghost is the mirror image of the cell's own particle.
  for (std::size_t f = 0; f < m.n_faces(); ++f) {
    if (!m.is_wall_face(f)) continue;
    const int g = m.face_right[f] - static_cast<int>(m.n_cells);
    EXPECT_EQ(m.ghost_source[g], m.face_left[f]);
  }
}

TEST(VoronoiMesh, RandomPointsCloseInsideTheBox) {
  const Domain d{-1.0, 2.0, 0.5, 1.5};
  for (unsigned seed : {1u, 2u, 3u}) expect_consistent(build(random_points(d, 2000, seed), d), d);
}

TEST(VoronoiMesh, JitteredLatticeCloses) {
  const Domain d{0.0, 1.0, 0.0, 1.0};
  expect_consistent(build(jittered_lattice(d, 40, 40, 0.2, 7), d), d);
}

TEST(VoronoiMesh, ExactSquareLatticeGivesSquareCells) {
  const Domain d{0.0, 2.0, 0.0, 1.0};
  const Built b = build(jittered_lattice(d, 40, 20, 0.0, 0), d);
  expect_consistent(b, d);
  const double h = 0.05;
  for (std::size_t c = 0; c < b.mesh.n_cells; ++c) {
    EXPECT_NEAR(b.mesh.cell_area[c], h * h, 1e-14);
    EXPECT_EQ(b.mesh.cell_face_offset[c + 1] - b.mesh.cell_face_offset[c], 4);
  }
}

TEST(VoronoiMesh, SameCellsWhateverTheParticleOrder) {
  const Domain d{0.0, 1.0, 0.0, 1.0};
  const Particles p = random_points(d, 500, 11);
  std::vector<int> perm(p.size());
  std::iota(perm.begin(), perm.end(), 0);
  std::shuffle(perm.begin(), perm.end(), std::mt19937(5));
  Particles q;
  for (int i : perm) q.add(p.x[i], p.y[i], 0, 0, 1, 1, 1, 0, false);
  const Built a = build(p, d), b = build(q, d);
  ASSERT_EQ(a.mesh.n_faces(), b.mesh.n_faces());
  auto neighbours = [](const Mesh& m, int c, const std::vector<int>& to_original) {
    std::vector<std::pair<int, long>> out;
    for (int k = m.cell_face_offset[c]; k < m.cell_face_offset[c + 1]; ++k) {
      const int f = m.cell_faces[k];
      const int nb = m.neighbour(f, c);
      out.emplace_back(nb < static_cast<int>(m.n_cells) ? to_original[nb] : -1,
                       std::lround(m.face_length[f] * 1e9));
    }
    std::sort(out.begin(), out.end());
    return out;
  };
  std::vector<int> identity(p.size());
  std::iota(identity.begin(), identity.end(), 0);
  for (std::size_t j = 0; j < q.size(); ++j) {
    const int i = perm[j];
    EXPECT_NEAR(a.mesh.cell_area[i], b.mesh.cell_area[j], 1e-15);
    EXPECT_EQ(neighbours(a.mesh, i, identity), neighbours(b.mesh, static_cast<int>(j), perm));
  }
}

TEST(VoronoiMesh, MovedVerticesFollowAffineMotionAndStillTileTheBox) {
  // Compression along x about the box centre: every vertex whose triangle has only real
  // particles is carried affinely, so those cells shrink by exactly the determinant 0.99.
  const Domain d{0.0, 1.0, 0.0, 1.0};
  Particles p = random_points(d, 400, 3);
  Built b = build(p, d);
  const Mesh before = b.mesh;
  for (std::size_t i = 0; i < p.size(); ++i) p.x[i] = 0.5 + 0.99 * (p.x[i] - 0.5);
  update_point_positions(p, b.mesh, b.points);
  ASSERT_TRUE(VertexMotion().move(b.points, {}, {}, b.mesh));
  double total = 0.0;
  int interior = 0;
  for (std::size_t c = 0; c < b.mesh.n_cells; ++c) {
    total += b.mesh.cell_area[c];
    bool all_real = true;
    for (int k = b.mesh.cell_face_offset[c]; k < b.mesh.cell_face_offset[c + 1]; ++k) {
      const int v = b.mesh.first_vertex(b.mesh.cell_faces[k], static_cast<int>(c));
      for (int j = 0; j < 3; ++j)
        all_real = all_real && b.mesh.vertex_point[3 * v + j] < static_cast<int>(p.size());
    }
    if (!all_real) continue;
    ++interior;
    EXPECT_NEAR(b.mesh.cell_area[c], 0.99 * before.cell_area[c], 1e-14);
  }
  EXPECT_GT(interior, 250);
  // Wall vertices slide along their walls, so the cells still tile the box exactly.
  EXPECT_NEAR(total, d.area(), 1e-12);
}

TEST(VoronoiMesh, TangledMeshIsDetected) {
  const Domain d{0.0, 1.0, 0.0, 1.0};
  Particles p = jittered_lattice(d, 10, 10, 0.0, 0);
  Built b = build(p, d);
  std::swap(p.x[44], p.x[45]);  // two neighbours pass through each other
  update_point_positions(p, b.mesh, b.points);
  EXPECT_FALSE(VertexMotion().move(b.points, {}, {}, b.mesh));
}

// Cells that carry no fluxes (the kinematic void) may tangle among themselves; a tangle that
// reaches a face of any other cell still invalidates the mesh.
TEST(VoronoiMesh, CellsAllowedToTangleOnlyAmongThemselves) {
  const Domain d{0.0, 1.0, 0.0, 1.0};
  Particles p = jittered_lattice(d, 10, 10, 0.0, 0);
  Built b = build(p, d);
  std::swap(p.x[44], p.x[45]);
  update_point_positions(p, b.mesh, b.points);
  std::vector<std::uint8_t> may_tangle(p.size(), 0);
  // The faces that invert belong to 44, 45 and the cells around them: flag that block.
  for (int row = 3; row <= 5; ++row)
    for (int col = 3; col <= 6; ++col) may_tangle[10 * row + col] = 1;
  EXPECT_TRUE(VertexMotion().move(b.points, {}, may_tangle, b.mesh));
  may_tangle[45] = 0;  // one of the pair must now keep its geometry: the face between them inverts
  EXPECT_FALSE(VertexMotion().move(b.points, {}, may_tangle, b.mesh));
}

// A sliver face at a free surface (between a cell that may tangle, the kinematic void, and
// one that may not) may turn over; a longer one, or a sliver between two material cells, may
// not (mesh/geometry.hpp).
TEST(VoronoiMesh, ASliverFaceAtAFreeSurfaceMayTurnOver) {
  const Domain d{0.0, 1.0, 0.0, 1.0};
  const Particles p = jittered_lattice(d, 10, 10, 1e-7, 3);  // nearly co-circular: slivers
  Built b = build(p, d);
  long sliver = -1;
  for (std::size_t f = 0; f < b.mesh.n_faces() && sliver < 0; ++f)
    if (!b.mesh.is_boundary_face(f) && b.mesh.face_length[f] < 1e-4 * 0.1) sliver = static_cast<long>(f);
  ASSERT_GE(sliver, 0);
  const int l = b.mesh.face_left[sliver], r = b.mesh.face_right[sliver];
  // Turn it over: its two vertices trade places (they are within 1e-5 of the spacing).
  const int va = b.mesh.face_vertex_a[sliver], vb = b.mesh.face_vertex_b[sliver];
  std::swap(b.mesh.vertex_x[va], b.mesh.vertex_x[vb]);
  std::swap(b.mesh.vertex_y[va], b.mesh.vertex_y[vb]);
  std::vector<std::uint8_t> may_tangle(p.size(), 0);
  EXPECT_FALSE(compute_face_and_cell_geometry(b.points, b.mesh, may_tangle));  // two materials
  may_tangle[static_cast<std::size_t>(r)] = 1;  // its right cell void: a free surface
  EXPECT_TRUE(compute_face_and_cell_geometry(b.points, b.mesh, may_tangle));
  // The same face turned over at a tenth of its points' distance is no sliver.
  const double ex = b.mesh.vertex_x[va] - b.mesh.vertex_x[vb], ey = b.mesh.vertex_y[va] - b.mesh.vertex_y[vb];
  const double join = std::hypot(b.points.x[r] - b.points.x[l], b.points.y[r] - b.points.y[l]);
  const double stretch = 0.05 * join / std::hypot(ex, ey);
  b.mesh.vertex_x[va] += stretch * ex;
  b.mesh.vertex_y[va] += stretch * ey;
  b.mesh.vertex_x[vb] -= stretch * ex;
  b.mesh.vertex_y[vb] -= stretch * ey;
  EXPECT_FALSE(compute_face_and_cell_geometry(b.points, b.mesh, may_tangle));
}

// The error a mesh of these particles stops with (empty if none).
std::string mesh_error(const Particles& p, const Domain& d) {
  Mesh m;
  PointPositions pts;
  try {
    build_voronoi_mesh(p, d, m, pts);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return std::string();
}

TEST(VoronoiMesh, ParticleOutsideTheDomainIsAnError) {
  const Domain d{0.0, 1.0, 0.0, 1.0};
  Particles p = random_points(d, 50, 1);
  p.x[7] = 1.5;
  const std::string what = mesh_error(p, d);
  EXPECT_NE(what.find("outside the domain"), std::string::npos) << what;
  EXPECT_NE(what.find("crossed a wall in one step"), std::string::npos) << what;
}

// A particle on a wall got there by being pressed against it step after step (a step covers at
// most half the distance to a wall), not by crossing it: the report says so and names the wall.
TEST(VoronoiMesh, ParticleSqueezedOntoAWallIsNamedAsSuch) {
  const Domain d{0.0, 1.0, 0.0, 1.0};
  Particles p = random_points(d, 50, 1);
  p.x[7] = 0.0;
  const std::string what = mesh_error(p, d);
  EXPECT_NE(what.find("particle 7"), std::string::npos) << what;
  EXPECT_NE(what.find("on the wall x_min"), std::string::npos) << what;
  EXPECT_NE(what.find("squeezed onto the wall"), std::string::npos) << what;
}

}  // namespace
}  // namespace tessera
