// The vertex motion between rebuilds (mesh/vertex_motion.hpp): each vertex carried by its
// triangle's affine motion, then corrected so that its faces move as their fluxes say.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "tessera/mesh/geometry.hpp"
#include "tessera/mesh/vertex_motion.hpp"
#include "tessera/mesh/voronoi_builder.hpp"
#include "jittered_lattice.hpp"

namespace tessera {
namespace {

using testing_mesh::jittered_lattice;

constexpr double kPi = 3.14159265358979323846;

struct Velocity {
  double u, v;
};

// A swirl with no normal velocity on the unit box's walls, far from affine.
Velocity swirl(double x, double y) {
  return {0.05 * std::sin(kPi * x) * std::sin(2.0 * kPi * y),
          0.05 * std::sin(2.0 * kPi * x) * std::sin(kPi * y)};
}

// An affine flow: compression, shear and rotation.
Velocity affine(double x, double y) { return {-0.02 * x + 0.01 * y, 0.015 * x - 0.005 * y}; }

struct Step {
  Mesh mesh;
  PointPositions points;
  std::vector<double> area_by_flux;  // each cell's area plus what its faces' fluxes sweep
};

// The mesh of the particles moved by dt times the flow, the faces told to move by dt u . n at
// their midpoints (their flux), and the cells' areas that flux gives them.
template <class Flow>
Step moved(Particles p, const Domain& d, Flow flow, double dt, bool correct) {
  Step s;
  build_voronoi_mesh(p, d, s.mesh, s.points);
  VertexMotion motion;
  motion.mesh_built(s.points, s.mesh);
  std::vector<double> displacement(s.mesh.n_faces());
  for (std::size_t f = 0; f < s.mesh.n_faces(); ++f) {
    const Velocity w = flow(s.mesh.face_mid_x[f], s.mesh.face_mid_y[f]);
    displacement[f] = s.mesh.is_boundary_face(f)
                          ? std::numeric_limits<double>::quiet_NaN()
                          : dt * (w.u * s.mesh.face_normal_x[f] + w.v * s.mesh.face_normal_y[f]);
  }
  s.area_by_flux = s.mesh.cell_area;
  for (std::size_t c = 0; c < s.mesh.n_cells; ++c)
    for (int k = s.mesh.cell_face_offset[c]; k < s.mesh.cell_face_offset[c + 1]; ++k) {
      const int f = s.mesh.cell_faces[k];
      if (!s.mesh.is_boundary_face(f))
        s.area_by_flux[c] += s.mesh.outward_sign(f, static_cast<int>(c)) * s.mesh.face_length[f] * displacement[f];
    }
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Velocity w = flow(p.x[i], p.y[i]);
    p.x[i] += dt * w.u;
    p.y[i] += dt * w.v;
  }
  update_point_positions(p, s.mesh, s.points);
  EXPECT_TRUE(motion.move(s.points, correct ? std::span<const double>(displacement) : std::span<const double>(), {}, s.mesh));
  return s;
}

// The largest |area - area by flux| / area over the cells.
double largest_mismatch(const Step& s) {
  double largest = 0.0;
  for (std::size_t c = 0; c < s.mesh.n_cells; ++c)
    largest = std::max(largest, std::abs(s.mesh.cell_area[c] - s.area_by_flux[c]) / s.area_by_flux[c]);
  return largest;
}

const Domain kBox{0.0, 1.0, 0.0, 1.0};

TEST(VertexMotion, AffineFlowNeedsNoCorrection) {
  // The affine motion moves each face by the flow at its midpoint (the mean of its vertices'
  // displacements): nothing is left to correct, and the cells are the affine motion's (whose
  // areas scale by the determinant exactly: VoronoiMesh.MovedVerticesFollowAffineMotion...).
  // Only away from the walls, whose vertices slide along them (the flow crosses
  // the walls), and the correction's reach from there (a vertex ring per sweep).
  const Particles p = jittered_lattice(kBox, 20, 20, 0.3, 5);
  const Step affine_only = moved(p, kBox, affine, 0.1, false);
  const Step corrected = moved(p, kBox, affine, 0.1, true);
  const auto central = [](double x, double y) { return std::min({x, y, 1.0 - x, 1.0 - y}) > 0.35; };
  int vertices = 0, cells = 0;
  for (std::size_t v = 0; v < corrected.mesh.n_vertices(); ++v) {
    if (!central(corrected.mesh.vertex_x[v], corrected.mesh.vertex_y[v])) continue;
    ++vertices;
    EXPECT_LT(std::abs(corrected.mesh.vertex_offset_x[v]), 1e-15);
    EXPECT_LT(std::abs(corrected.mesh.vertex_offset_y[v]), 1e-15);
  }
  for (std::size_t c = 0; c < p.size(); ++c) {
    if (!central(corrected.points.x[c], corrected.points.y[c])) continue;
    ++cells;
    EXPECT_NEAR(corrected.mesh.cell_area[c], affine_only.mesh.cell_area[c], 1e-17);
  }
  EXPECT_GT(vertices, 50);
  EXPECT_GT(cells, 25);
}

TEST(VertexMotion, CellAreasFollowTheirFluxInANonAffineFlow) {
  // In the swirl (displacements up to 0.2 % of the spacing) the affine motion alone leaves
  // the cells' areas off the flux's (the faces' midpoints do not move with the flow there).
  // One vertex's least squares leaves about 40 % of its faces' shortfall (three faces, two
  // coordinates: 2.5 times better than the affine motion alone, measured); each sweep shares
  // the rest with the faces' other vertices: two sweeps 3.6 times better, four 9.4 times.
  const Particles p = jittered_lattice(kBox, 20, 20, 0.2, 7);
  const double affine_only = largest_mismatch(moved(p, kBox, swirl, 0.002, false));
  const double corrected = largest_mismatch(moved(p, kBox, swirl, 0.002, true));
  EXPECT_GT(affine_only, 1e-5);
  EXPECT_LT(corrected, affine_only / 3.0) << "affine alone " << affine_only << ", corrected " << corrected;
}

TEST(VertexMotion, SliversMoveAsOneVertex) {
  // A square lattice nudged by 1e-7 of its spacing: the four points of each square are
  // nearly co-circular, and their Voronoi vertex splits into two joined by a sliver face. Its
  // two vertices are one cluster and move by one correction, so the sliver does not turn over
  // in the swirl.
  const Particles p = jittered_lattice(kBox, 20, 20, 1e-7, 11);
  Mesh mesh;
  PointPositions points;
  build_voronoi_mesh(p, kBox, mesh, points);
  VertexMotion().mesh_built(points, mesh);
  long joined = 0;
  for (std::size_t v = 0; v < mesh.n_vertices(); ++v) joined += mesh.vertex_cluster[v] != static_cast<int>(v);
  EXPECT_GT(joined, 100);
  moved(p, kBox, swirl, 0.02, true);  // expects the mesh untangled
}

}  // namespace
}  // namespace tessera
