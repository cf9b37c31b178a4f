// Region shapes and lattices: polygons and annuli, the graded square lattice, the paper's
// circumferential rings (section 4.2: the shell's Voronoi cells give its exact radii), region
// masses, and the radial initial velocity of eq. (55).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include <fmt/format.h>

#include "tessera/core/error.hpp"
#include "tessera/mesh/voronoi_builder.hpp"
#include "tessera/setup/deck.hpp"
#include "tessera/setup/regions.hpp"

namespace tessera {
namespace {

constexpr double kPi = std::numbers::pi;

Problem load_text(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::path(testing::TempDir()) / (name + ".toml");
  std::ofstream(path) << text;
  return load_deck(path);
}

double total_mass(const Problem& problem, int material) {
  double mass = 0.0;
  for (std::size_t i = 0; i < problem.particles.size(); ++i)
    if (problem.particles.material[i] == material) mass += problem.particles.mass[i];
  return mass;
}

TEST(Shapes, ConcavePolygonContainsItsInteriorAndBoundaryOnly) {
  const Polygon l_shape{{{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}};
  EXPECT_TRUE(is_simple(l_shape));
  EXPECT_DOUBLE_EQ(signed_area(l_shape), 3.0);
  EXPECT_TRUE(contains(l_shape, 0.5, 1.5));
  EXPECT_TRUE(contains(l_shape, 1.5, 0.5));
  EXPECT_FALSE(contains(l_shape, 1.5, 1.5));  // the notch
  EXPECT_TRUE(contains(l_shape, 1.0, 1.5));   // on an edge
  EXPECT_TRUE(contains(l_shape, 2.0, 1.0));   // a vertex
  EXPECT_FALSE(contains(l_shape, -0.1, 0.5));
}

TEST(Shapes, NonSimplePolygonsAreRecognised) {
  EXPECT_FALSE(is_simple(Polygon{{{0, 0}, {1, 1}, {1, 0}, {0, 1}}}));     // bow tie
  EXPECT_FALSE(is_simple(Polygon{{{0, 0}, {1, 0}, {2, 0}}}));             // no area
  EXPECT_FALSE(is_simple(Polygon{{{0, 0}, {2, 0}, {1, 0}, {1, 1}}}));     // folds back
  EXPECT_FALSE(is_simple(Polygon{{{0, 0}, {1, 0}, {1, 0}, {1, 1}}}));     // repeated vertex
  EXPECT_TRUE(is_simple(Polygon{{{0, 0}, {0, 1}, {1, 1}, {1, 0}}}));      // clockwise square
}

TEST(Shapes, AnnulusHoldsTheRingBetweenItsRadii) {
  const Annulus shell{1.0, 2.0, 0.8, 1.0};
  EXPECT_FALSE(contains(shell, 1.0, 2.0));
  EXPECT_TRUE(contains(shell, 1.9, 2.0));
  EXPECT_TRUE(contains(shell, 1.0, 1.2));  // on the inner radius
  EXPECT_FALSE(contains(shell, 2.01, 2.0));
  const BoundingBox box = bounding_box(shell);
  EXPECT_DOUBLE_EQ(box.x_min, 0.0);
  EXPECT_DOUBLE_EQ(box.y_max, 3.0);
}

TEST(Lattices, GradedLatticeWithoutGrowthIsTheSquareLattice) {
  const BoundingBox box{0.0, 1.0, 0.0, 0.5};
  const auto square = lattice_points(Lattice::square, 0.1, box, box);
  for (const BoxEdge edge : {BoxEdge::y_min, BoxEdge::x_min}) {
    const LatticeFill graded = graded_lattice_points(0.1, {1.0, edge}, box, box);
    ASSERT_EQ(graded.points.size(), square.size());
    for (std::size_t k = 0; k < square.size(); ++k) {
      EXPECT_DOUBLE_EQ(graded.cell_area[k], 0.01);
      const bool found = std::any_of(square.begin(), square.end(), [&](const Point& p) {
        return std::abs(p.x - graded.points[k].x) < 1e-12 && std::abs(p.y - graded.points[k].y) < 1e-12;
      });
      EXPECT_TRUE(found) << graded.points[k].x << ", " << graded.points[k].y;
    }
  }
}

TEST(Lattices, GradedRowsGrowGeometricallyAwayFromTheirEdge) {
  const BoundingBox box{0.0, 1.0, 0.0, 1.0};
  const double h = 0.01, growth = 1.2;
  const LatticeFill fill = graded_lattice_points(h, {growth, BoxEdge::x_max}, box, box);
  // Row k (from x = 1) is h growth^k wide, its centre at 1 - h (growth^k - 1)/(growth - 1)
  // - h growth^k / 2, its points h growth^k apart in y.
  double covered = 0.0;
  for (std::size_t n = 0; n < fill.points.size(); ++n) {
    const double step = std::sqrt(fill.cell_area[n]);
    const double k = std::round(std::log(step / h) / std::log(growth));
    EXPECT_NEAR(step, h * std::pow(growth, k), 1e-12);
    const double centre = 1.0 - h * (std::pow(growth, k) - 1.0) / (growth - 1.0) - 0.5 * step;
    EXPECT_NEAR(fill.points[n].x, centre, 1e-12);
    const double j = fill.points[n].y / step - 0.5;
    EXPECT_NEAR(j, std::round(j), 1e-9);
    covered += fill.cell_area[n];
  }
  EXPECT_LT(fill.points.size(), 2000u);  // 10,000 at the uniform spacing
  EXPECT_LE(covered, 1.0 + 1e-12);
  EXPECT_GT(covered, 0.75);  // the gaps are the last row's and the ends of each row
}

// grow_from = "y_centre": rows grow both ways from the box's middle line y = 0.5, mirror images
// of each other: row k on either side is h growth^k wide, its centre h (growth^k - 1)/(growth
// - 1) + h growth^k / 2 from the line.
TEST(Lattices, GradedRowsGrowBothWaysFromTheMiddleLine) {
  const BoundingBox box{0.0, 1.0, 0.0, 1.0};
  const double h = 0.01, growth = 1.2;
  const LatticeFill fill = graded_lattice_points(h, {growth, BoxEdge::y_centre}, box, box);
  std::size_t below = 0, above = 0;
  for (std::size_t n = 0; n < fill.points.size(); ++n) {
    const double step = std::sqrt(fill.cell_area[n]);
    const double k = std::round(std::log(step / h) / std::log(growth));
    EXPECT_NEAR(step, h * std::pow(growth, k), 1e-12);
    const double offset = h * (std::pow(growth, k) - 1.0) / (growth - 1.0) + 0.5 * step;
    EXPECT_NEAR(std::abs(fill.points[n].y - 0.5), offset, 1e-12);
    (fill.points[n].y < 0.5 ? below : above) += 1;
  }
  EXPECT_EQ(below, above);
  EXPECT_GT(below, 0u);
}

// The paper's shell (section 4.2, Table II): beryllium, R0 = 80 mm, R1 = 100 mm, 20 rings of
// 256 particles, collapsing with u_r = u0 R0 / r (eq. 55), u0 = -417.1 m/s. Void-like
// aluminium fills the box: rings of the same width inside and outside the shell (rotated so
// the rings on either side of each shell radius are aligned), a hexagonal core and a square
// background.
constexpr const char* kShellDeck = R"([run]
end_time = 1e-6

[domain]
x_min = -0.13
x_max = 0.13
y_min = -0.13
y_max = 0.13

[[material]]
name = "void"
library = "aluminium"

[[material]]
name = "shell"
library = "beryllium"

[[region]]
material = "void"
shape = "rectangle"
x_min = -0.13
x_max = 0.13
y_min = -0.13
y_max = 0.13
spacing = 0.002
density = 2785.0
pressure = 0.0

[[region]]
material = "void"
shape = "circle"
centre = [0.0, 0.0]
radius = 0.05
lattice = "hexagonal"
spacing = 0.0015
density = 2785.0
pressure = 0.0

[[region]]
material = "void"
shape = "annulus"
centre = [0.0, 0.0]
inner_radius = 0.05
outer_radius = 0.08
lattice = "rings"
n_rings = 30
n_per_ring = 256
ring_rotation = 0.5
density = 2785.0
pressure = 0.0

[[region]]
material = "void"
shape = "annulus"
centre = [0.0, 0.0]
inner_radius = 0.1
outer_radius = 0.12
lattice = "rings"
n_rings = 20
n_per_ring = 256
ring_rotation = 0.5
density = 2785.0
pressure = 0.0

[[region]]
material = "shell"
shape = "annulus"
centre = [0.0, 0.0]
inner_radius = 0.08
outer_radius = 0.1
lattice = "rings"
n_rings = 20
n_per_ring = 256
density = 1845.0
internal_energy = 0.0
velocity_radial = {u0 = -417.1, r0 = 0.08, centre = [0.0, 0.0]}
)";

constexpr double kInnerRadius = 0.08, kOuterRadius = 0.1, kRingWidth = 0.001;

// The paper's round projectile (section 4.4): a 10 mm disc of rings as one region. At
// spacing R/38, ring i holds about 2 pi (i + 1/2) points: pi 38^2 = 4,536 in all, the paper's
// 4,505 within 1 %; the points of every ring are about one spacing apart, and the lattice
// cells add up to the disc's area, so its mass is density x pi R^2.
TEST(ConcentricLattice, OneRegionFillsTheRoundProjectile) {
  constexpr double kRadius = 0.005, kSpacing = kRadius / 38.0;
  const Problem problem = load_text("disc", fmt::format(R"([run]
end_time = 1e-6
[domain]
x_min = -0.006
x_max = 0.006
y_min = -0.006
y_max = 0.006
[[material]]
name = "steel"
library = "steel"
[[region]]
material = "steel"
shape = "circle"
centre = [0.0, 0.0]
radius = {}
lattice = "concentric"
spacing = {}
density = 7900.0
pressure = 0.0
)", kRadius, kSpacing));
  const Particles& p = problem.particles;
  EXPECT_NEAR(static_cast<double>(p.size()), kPi * 38.0 * 38.0, 0.005 * kPi * 38.0 * 38.0);
  EXPECT_NEAR(static_cast<double>(p.size()), 4505.0, 0.01 * 4505.0);
  EXPECT_NEAR(total_mass(problem, 0), 7900.0 * kPi * kRadius * kRadius, 1e-12 * 7900.0 * kPi * kRadius * kRadius);
  // Neighbours along a ring: every point's nearest neighbour lies 0.7-1.3 spacings away.
  for (std::size_t i = 0; i < p.size(); ++i) {
    double nearest = 1e300;
    for (std::size_t j = 0; j < p.size(); ++j)
      if (j != i) nearest = std::min(nearest, std::hypot(p.x[j] - p.x[i], p.y[j] - p.y[i]));
    EXPECT_GT(nearest, 0.7 * kSpacing) << i;
    EXPECT_LT(nearest, 1.3 * kSpacing) << i;
  }
}

// Void graded radially around a 5 mm body: an annulus from 5 to 20 mm at spacing 0.25 mm with
// growth 1.1. The rings widen by 1.1 each (the widths h g^i scaled to end at 20 mm), every
// ring's points lie about its width apart along it, the innermost at about h, and the cells
// add up to the annulus (mass density x pi (R1^2 - R0^2)); far fewer points than at h.
TEST(ConcentricLattice, GradedRadiallyTheRingsWidenByTheGrowth) {
  constexpr double kInner = 0.005, kOuter = 0.020, kSpacing = 0.00025, kGrowth = 1.1;
  const Problem problem = load_text("graded_void", fmt::format(R"([run]
end_time = 1e-6
[domain]
x_min = -0.021
x_max = 0.021
y_min = -0.021
y_max = 0.021
[[material]]
name = "void"
eos = "stiffened_gas"
reference_density = 2785.0
bulk_sound_speed = 5328.0
gruneisen_gamma = 2.0
hugoniot_slope = 1.338
[[region]]
material = "void"
void = true
shape = "annulus"
centre = [0.0, 0.0]
inner_radius = {}
outer_radius = {}
lattice = "concentric"
spacing = {}
spacing_growth = {}
density = 2785.0
internal_energy = 0.0
)", kInner, kOuter, kSpacing, kGrowth));
  const Particles& p = problem.particles;
  EXPECT_NEAR(total_mass(problem, 0), 2785.0 * kPi * (kOuter * kOuter - kInner * kInner),
              1e-12 * 2785.0 * kPi * kOuter * kOuter);
  // The rings' radii, from the points.
  std::vector<double> radii;
  for (std::size_t i = 0; i < p.size(); ++i) radii.push_back(std::hypot(p.x[i], p.y[i]));
  std::sort(radii.begin(), radii.end());
  radii.erase(std::unique(radii.begin(), radii.end(), [](double a, double b) { return b - a < 1e-9; }),
              radii.end());
  ASSERT_GE(radii.size(), 10u);
  EXPECT_NEAR(radii[0] - kInner, 0.5 * kSpacing, 0.1 * kSpacing);  // the innermost ring at ~h
  // Between the middle rings the gaps grow by the growth factor (the outermost is adjusted).
  for (std::size_t k = 1; k + 2 < radii.size(); ++k)
    EXPECT_NEAR((radii[k + 1] - radii[k]) / (radii[k] - radii[k - 1]), kGrowth, 1e-9) << k;
  EXPECT_LT(static_cast<double>(p.size()), 0.2 * kPi * (kOuter * kOuter - kInner * kInner) / (kSpacing * kSpacing));
}

TEST(ConcentricLattice, NeedsARoundShape) {
  EXPECT_THROW(load_text("square_rings", R"([run]
end_time = 1e-6
[domain]
x_min = 0.0
x_max = 1.0
y_min = 0.0
y_max = 1.0
[[material]]
name = "gas"
eos = "ideal_gas"
gamma = 1.4
[[region]]
material = "gas"
shape = "rectangle"
x_min = 0.0
x_max = 1.0
y_min = 0.0
y_max = 1.0
lattice = "concentric"
spacing = 0.1
density = 1.0
pressure = 1.0
)"),
               InputError);
}

TEST(RingLattice, ShellHasTwentyRingsOf256AndTheAnnulusMass) {
  const Problem problem = load_text("shell", kShellDeck);
  const Particles& p = problem.particles;
  std::size_t shell = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.material[i] != 1) continue;
    ++shell;
    // Ring centres at R0 + (i + 1/2) dr.
    const double ring = (std::hypot(p.x[i], p.y[i]) - kInnerRadius) / kRingWidth - 0.5;
    EXPECT_NEAR(ring, std::round(ring), 1e-9);
  }
  EXPECT_EQ(shell, 20u * 256u);
  const double annulus_area = kPi * (kOuterRadius * kOuterRadius - kInnerRadius * kInnerRadius);
  EXPECT_NEAR(total_mass(problem, 1), 1845.0 * annulus_area, 1e-12 * 1845.0 * annulus_area);
}

TEST(RingLattice, RadialVelocityIsEquation55) {
  const Problem problem = load_text("shell_velocity", kShellDeck);
  const Particles& p = problem.particles;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double r = std::hypot(p.x[i], p.y[i]);
    if (p.material[i] != 1) {
      EXPECT_EQ(p.u[i], 0.0);
      EXPECT_EQ(p.v[i], 0.0);
      continue;
    }
    const double radial = (p.u[i] * p.x[i] + p.v[i] * p.y[i]) / r;
    const double tangential = (p.v[i] * p.x[i] - p.u[i] * p.y[i]) / r;
    EXPECT_NEAR(radial, -417.1 * kInnerRadius / r, 1e-9);
    EXPECT_NEAR(tangential, 0.0, 1e-9);
  }
}

TEST(RingLattice, VoronoiCellsGiveTheExactShellRadii) {
  const Problem problem = load_text("shell_voronoi", kShellDeck);
  Mesh mesh;
  PointPositions points;
  build_voronoi_mesh(problem.particles, problem.domain, mesh, points);
  const auto& material = problem.particles.material;
  std::size_t inner_faces = 0, outer_faces = 0;
  double worst = 0.0;
  for (std::size_t f = 0; f < mesh.n_faces(); ++f) {
    const int left = mesh.face_left[f], right = mesh.face_right[f];
    if (mesh.is_wall_face(f) || (material[left] == 1) == (material[right] == 1)) continue;
    const int shell = material[left] == 1 ? left : right;
    const bool inner = std::hypot(points.x[shell], points.y[shell]) < 0.5 * (kInnerRadius + kOuterRadius);
    const double radius = std::hypot(mesh.face_mid_x[f], mesh.face_mid_y[f]);
    const double error = std::abs(radius - (inner ? kInnerRadius : kOuterRadius)) / kRingWidth;
    worst = std::max(worst, error);
    ++(inner ? inner_faces : outer_faces);
  }
  // One face per particle of the innermost and outermost rings: no slivers.
  EXPECT_EQ(inner_faces, 256u);
  EXPECT_EQ(outer_faces, 256u);
  EXPECT_LT(worst, 1e-3) << "largest distance of a shell-surface face from its radius, in ring widths";
  // The shell's cells hold the annulus' area but for its polygonal surfaces' O(theta^2) excess
  // (5.0e-5 here, theta = pi/256).
  double shell_area = 0.0;
  for (std::size_t c = 0; c < mesh.n_cells; ++c)
    if (material[c] == 1) shell_area += mesh.cell_area[c];
  const double annulus_area = kPi * (kOuterRadius * kOuterRadius - kInnerRadius * kInnerRadius);
  EXPECT_NEAR(shell_area / annulus_area, 1.0, 1e-4);
}

// Polygons and square-lattice annuli: the lattice cells' total area is the shape's area, to
// a boundary layer of cells.
constexpr const char* kPolygonDeck = R"([run]
end_time = 1.0

[domain]
x_min = 0.0
x_max = 1.0
y_min = 0.0
y_max = 1.0

[[material]]
name = "gas"
eos = "ideal_gas"
gamma = 1.4

[[material]]
name = "metal"
library = "steel"

[[region]]
material = "gas"
shape = "rectangle"
x_min = 0.0
x_max = 1.0
y_min = 0.0
y_max = 1.0
spacing = 0.01
density = 1.0
pressure = 1.0

[[region]]
material = "metal"
shape = "polygon"
vertices = [[0.1, 0.1], [0.5, 0.1], [0.5, 0.3], [0.3, 0.3], [0.3, 0.5], [0.1, 0.5]]
spacing = 0.01
density = 7900.0
pressure = 0.0

[[region]]
material = "metal"
shape = "polygon"
vertices = [[0.6, 0.6], [0.9, 0.65], [0.8, 0.9], [0.7, 0.75]]
spacing = 0.002
density = 7900.0
pressure = 0.0

[[region]]
material = "metal"
shape = "annulus"
centre = [0.75, 0.25]
inner_radius = 0.1
outer_radius = 0.2
lattice = "hexagonal"
spacing = 0.002
density = 7900.0
pressure = 0.0
)";

TEST(RegionMass, PolygonsAndAnnulusHoldDensityTimesArea) {
  const Problem problem = load_text("polygons", kPolygonDeck);
  const Particles& p = problem.particles;
  double l_shape = 0.0, quadrilateral = 0.0, annulus = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.material[i] != 1) continue;
    if (p.x[i] < 0.52 && p.y[i] < 0.55)
      l_shape += p.mass[i];
    else if (p.y[i] > 0.55)
      quadrilateral += p.mass[i];
    else
      annulus += p.mass[i];
  }
  // The L's edges lie on lattice cell edges: its 0.12 m^2 is filled exactly.
  EXPECT_NEAR(l_shape, 7900.0 * 0.12, 1e-9);
  // A concave quadrilateral, shoelace area 0.04 m^2; its edges cut lattice cells: the error is
  // a fraction of the boundary layer, perimeter x h.
  const double quadrilateral_area = 0.04, quadrilateral_perimeter = 0.93395;
  EXPECT_NEAR(quadrilateral, 7900.0 * quadrilateral_area, 7900.0 * 0.25 * quadrilateral_perimeter * 0.002);
  const double annulus_area = kPi * (0.2 * 0.2 - 0.1 * 0.1);
  EXPECT_NEAR(annulus, 7900.0 * annulus_area, 7900.0 * 0.25 * 2 * kPi * 0.3 * 0.002);
}

}  // namespace
}  // namespace tessera
