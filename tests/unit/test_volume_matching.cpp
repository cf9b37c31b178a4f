// Power weights (solver/volume_matching.hpp, docs/method.md "Cell volumes follow m / rho"): the
// face between two weighted points sits where the power distance says, the weights bring every
// material cell's area onto m / rho, void keeps weight 0, and every face keeps its margin.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "tessera/mesh/coordinates.hpp"
#include "tessera/mesh/geometry.hpp"
#include "tessera/mesh/voronoi_builder.hpp"
#include "tessera/solver/volume_matching.hpp"
#include "jittered_lattice.hpp"

namespace tessera {
namespace {

using testing_mesh::jittered_lattice;

TEST(PowerDiagram, TheFaceSitsAtThePowerBisector) {
  // Two points 0.4 apart in a walled unit box: the face is the line x = x_0 + (d^2 + w_0 -
  // w_1) / (2 d), so the cells are that wide and the box high.
  const Domain box{0.0, 1.0, 0.0, 1.0};
  Particles p;
  p.add(0.3, 0.5, 0, 0, 1, 1, 1, 0, false);
  p.add(0.7, 0.5, 0, 0, 1, 1, 1, 0, false);
  p.power_weight = {0.02, -0.01};
  Mesh mesh;
  PointPositions points;
  build_voronoi_mesh(p, box, mesh, points);
  const double face = 0.3 + (0.16 + 0.02 + 0.01) / 0.8;
  EXPECT_NEAR(mesh.cell_area[0], face, 1e-14);
  EXPECT_NEAR(mesh.cell_area[1], 1.0 - face, 1e-14);
}

// A jittered lattice in a walled box whose thermodynamic volumes m / rho are its Voronoi areas
// each off by up to +-amplitude (seeded), scaled to fill the box (a closed box holds its
// volume): the cell-to-cell errors the particles' motion leaves where the flow shears.
Particles perturbed_lattice(const Domain& box, Mesh& mesh, PointPositions& points, double amplitude) {
  Particles p = jittered_lattice(box, 30, 24, 0.2, 7);
  build_voronoi_mesh(p, box, mesh, points);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> error(-amplitude, amplitude);
  double total = 0.0;
  std::vector<double> target(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    target[i] = mesh.cell_area[i] * (1.0 + error(rng));
    total += target[i];
  }
  for (std::size_t i = 0; i < p.size(); ++i) p.mass[i] = p.density[i] * target[i] * box.area() / total;
  return p;
}

double largest_volume_error(const Mesh& mesh, const Particles& p) {
  double largest = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (!p.is_void[i]) largest = std::max(largest, std::abs(mesh.cell_area[i] / p.volume(i) - 1.0));
  return largest;
}

TEST(VolumeMatching, WeightsBringEveryCellOntoItsThermodynamicVolume) {
  const Domain box{0.0, 1.0, 0.0, 1.0};
  Mesh mesh;
  PointPositions points;
  Particles p = perturbed_lattice(box, mesh, points, 0.05);
  const double before = largest_volume_error(mesh, p);
  EXPECT_GT(before, 0.04);
  VolumeMatching matching;
  PlanarCoordinates planar;
  VoronoiMeshBuilder builder;
  double after = before;
  // Six weighted-Jacobi sweeps per rebuild damp the cell-to-cell part of the error by (1/3)^6,
  // the long-wave part far less (about 12 % per rebuild here): the first rebuild halves the
  // largest error, ten leave under 15 % of it (measured 2.3 % after one, 0.48 % after ten).
  VolumeMatchingControl control;
  control.enabled = true;
  for (int rebuild = 0; rebuild < 10; ++rebuild) {
    matching.update_weights(mesh, points, planar, control, p);
    builder.build(p, box, mesh, points);
    after = largest_volume_error(mesh, p);
    if (rebuild == 0) {
      EXPECT_LT(after, 0.6 * before);
    }
  }
  RecordProperty("largest_volume_error_before", std::to_string(before));
  RecordProperty("largest_volume_error_after", std::to_string(after));
  EXPECT_LT(after, 0.15 * before);
  // The masses and positions are untouched: only the faces moved.
  double total = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) total += mesh.cell_area[i];
  EXPECT_NEAR(total, box.area(), 1e-12);
}

TEST(VolumeMatching, CellsAtTheirVolumeKeepTheVoronoiMesh) {
  const Domain box{0.0, 1.0, 0.0, 1.0};
  Mesh mesh;
  PointPositions points;
  Particles p = perturbed_lattice(box, mesh, points, 0.0);
  VolumeMatching matching;
  PlanarCoordinates planar;
  matching.update_weights(mesh, points, planar, VolumeMatchingControl{}, p);
  for (std::size_t i = 0; i < p.size(); ++i) EXPECT_LT(std::abs(p.power_weight[i]), 1e-15);
}

TEST(VolumeMatching, VoidKeepsWeightZeroAndEveryFaceKeepsItsMargin) {
  // The left half is void, the right half material asking for twice its area: the weights grow
  // as far as the margin lets them, no further.
  const Domain box{0.0, 1.0, 0.0, 1.0};
  Particles p = jittered_lattice(box, 20, 20, 0.2, 3);
  Mesh mesh;
  PointPositions points;
  build_voronoi_mesh(p, box, mesh, points);
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.is_void[i] = p.x[i] < 0.5;
    p.mass[i] = 2.0 * p.density[i] * mesh.cell_area[i];
  }
  VolumeMatching matching;
  VolumeMatchingControl control;
  PlanarCoordinates planar;
  VoronoiMeshBuilder builder;
  for (int rebuild = 0; rebuild < 5; ++rebuild) {
    matching.update_weights(mesh, points, planar, control, p);
    builder.build(p, box, mesh, points);
  }
  const double room = 1.0 - 2.0 * control.face_margin;
  for (std::size_t f = 0; f < mesh.n_faces(); ++f) {
    const int l = mesh.face_left[f], r = mesh.face_right[f];
    const double dx = points.x[r] - points.x[l], dy = points.y[r] - points.y[l];
    const double d2 = dx * dx + dy * dy;
    // The face's distance from l along the join, (d^2 + w_l - w_r) / (2d), as a fraction of d.
    const double from_left = 0.5 * (1.0 + (points.weight[l] - points.weight[r]) / d2);
    EXPECT_GE(from_left, 0.5 * (1.0 - room) - 1e-12) << "face " << f;
    EXPECT_LE(from_left, 0.5 * (1.0 + room) + 1e-12) << "face " << f;
  }
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.is_void[i]) {
      EXPECT_EQ(p.power_weight[i], 0.0);
    }
  EXPECT_GT(*std::max_element(p.power_weight.begin(), p.power_weight.end()), 0.0);
}

// A column of material cells on the left wall with void beside it, the first void column
// pushed in to half a spacing from the material (x = 1.0 h instead of 1.5 h): each material
// cell needs its face with the void at x = h, half a spacing from its point, but its margin
// lets the weight put it no further than 0.9 of the distance to the void point, 0.45 h, so the
// weights alone leave it 5 % short. Moving the void aside by what the weight could not do
// (solver/volume_matching.hpp) brings it within the dead band in a few rebuilds; material
// particles do not move.
TEST(VolumeMatching, VoidTooCloseForTheWeightsIsMovedAside) {
  const double h = 0.1;
  const Domain box{0.0, 1.0, 0.0, 1.0};
  Particles p;
  for (int j = 0; j < 10; ++j) {
    const double y = (j + 0.5) * h;
    p.add(0.5 * h, y, 0, 0, h * h, 1.0, 1.0, 0, false);
    p.add(1.0 * h, y, 0, 0, h * h, 1.0, 1.0, 1, true);
    for (int i = 2; i < 10; ++i) p.add((i + 0.5) * h, y, 0, 0, h * h, 1.0, 1.0, 1, true);
  }
  const Particles start = p;
  Mesh mesh;
  PointPositions points;
  VoronoiMeshBuilder builder;
  builder.build(p, box, mesh, points);
  VolumeMatching matching;
  const VolumeMatchingControl control;
  const PlanarCoordinates planar;
  const auto shortfall = [&] {
    double worst = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (!p.is_void[i]) worst = std::max(worst, 1.0 - mesh.cell_area[i] / p.volume(i));
    return worst;
  };
  EXPECT_NEAR(shortfall(), 0.25, 1e-12);  // the Voronoi face at 0.75 h
  for (int rebuild = 0; rebuild < 3; ++rebuild) {
    matching.update_weights(mesh, points, planar, control, p);
    builder.build(p, box, mesh, points);
  }
  EXPECT_NEAR(shortfall(), 0.05, 1e-9);  // weights alone: the face at the margin, 0.95 h
  for (int rebuild = 0; rebuild < 5; ++rebuild) {
    matching.update_weights(mesh, points, planar, control, p);
    matching.move_void_aside(mesh, points, box, p);
    builder.build(p, box, mesh, points);
  }
  EXPECT_LT(shortfall(), 1e-3);
  for (std::size_t i = 0; i < p.size(); ++i)
    if (!p.is_void[i]) {
      EXPECT_EQ(p.x[i], start.x[i]);
      EXPECT_EQ(p.y[i], start.y[i]);
    }
}

}  // namespace
}  // namespace tessera
