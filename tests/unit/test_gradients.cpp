// Least-squares gradients and the Barth-Jespersen limiter on a random Voronoi mesh
// (docs/method.md, "Reconstruction and limiting").
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>

#include "tessera/mesh/voronoi_builder.hpp"
#include "tessera/numerics/barth_jespersen.hpp"
#include "tessera/numerics/ghost_values.hpp"
#include "tessera/numerics/least_squares_gradient.hpp"

namespace tessera {
namespace {

struct RandomMesh {
  Domain domain{0.0, 2.0, -1.0, 1.0};
  Particles particles;
  Mesh mesh;
  PointPositions points;
  std::vector<std::uint8_t> all_coupled;

  explicit RandomMesh(unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> ux(domain.x_min, domain.x_max), uy(domain.y_min, domain.y_max);
    for (int i = 0; i < 1500; ++i) particles.add(ux(rng), uy(rng), 0, 0, 1, 1, 1, 0, false);
    build_voronoi_mesh(particles, domain, mesh, points);
    all_coupled.assign(mesh.n_faces(), 1);
  }
  // A field sampled at every point, ghosts included (ghost values are the field at the ghost
  // position, as for a field symmetric about the walls only when it is).
  std::vector<double> sample(double (*f)(double, double)) const {
    std::vector<double> out(mesh.n_points());
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = f(points.x[i], points.y[i]);
    return out;
  }
};

// The stencil and least-squares factorisation of a random mesh with every face coupled.
struct CoupledGradient {
  CellStencil stencil;
  LeastSquaresGradient gradient;
  explicit CoupledGradient(const RandomMesh& r) {
    stencil.build(r.mesh, r.points, r.all_coupled);
    gradient.prepare(r.mesh, r.points, stencil);
  }
};

double linear(double x, double y) { return 3.0 - 2.0 * x + 0.5 * y; }
double smooth_bump(double x, double y) { return std::exp(-4.0 * ((x - 1) * (x - 1) + y * y)); }

TEST(LeastSquaresGradient, ExactForLinearFieldsOnARandomMesh) {
  RandomMesh r(17);
  const CoupledGradient coupled(r);
  const CellStencil& stencil = coupled.stencil;
  const LeastSquaresGradient& gradient = coupled.gradient;
  std::vector<double> gx, gy;
  gradient.gradient(r.mesh, stencil, r.sample(linear), gx, gy);
  for (std::size_t c = 0; c < r.mesh.n_cells; ++c) {
    EXPECT_NEAR(gx[c], -2.0, 1e-11);
    EXPECT_NEAR(gy[c], 0.5, 1e-11);
  }
}

TEST(LeastSquaresGradient, SkippedCellsGetZeroAndTheOthersTheSameBitForBit) {
  RandomMesh r(23);
  CellStencil stencil;
  stencil.build(r.mesh, r.points, r.all_coupled);
  LeastSquaresGradient every, some;
  every.prepare(r.mesh, r.points, stencil);
  std::vector<std::uint8_t> skip(r.mesh.n_cells);
  for (std::size_t c = 0; c < skip.size(); ++c) skip[c] = r.points.x[c] < 0.7 ? 1 : 0;
  some.prepare(r.mesh, r.points, stencil, skip);
  const std::vector<double> a = r.sample(smooth_bump), b = r.sample(linear);
  std::vector<double> ax, ay, bx, by, sax, say, sbx, sby;
  every.gradients(r.mesh, stencil, {{&a, &ax, &ay}, {&b, &bx, &by}});
  some.gradients(r.mesh, stencil, {{&a, &sax, &say}, {&b, &sbx, &sby}});
  for (std::size_t c = 0; c < skip.size(); ++c) {
    if (skip[c]) {
      EXPECT_EQ(sax[c], 0.0);
      EXPECT_EQ(sby[c], 0.0);
    } else {
      EXPECT_EQ(sax[c], ax[c]);
      EXPECT_EQ(say[c], ay[c]);
      EXPECT_EQ(sbx[c], bx[c]);
      EXPECT_EQ(sby[c], by[c]);
    }
  }
  // Two fields in one pass are each the same as alone.
  std::vector<double> lone_x, lone_y;
  every.gradient(r.mesh, stencil, a, lone_x, lone_y);
  EXPECT_EQ(lone_x, ax);
  EXPECT_EQ(lone_y, ay);
}

TEST(LeastSquaresGradient, UncoupledNeighboursAreIgnored) {
  // Cells left of x = 1 see a field that jumps by 100 across it only through faces that are
  // not coupled: their gradients must be those of their own side's linear field.
  RandomMesh r(5);
  std::vector<double> field = r.sample(linear);
  std::vector<std::uint8_t> coupled(r.mesh.n_faces());
  auto side = [&](int p) { return r.points.x[p] > 1.0; };
  for (std::size_t i = 0; i < field.size(); ++i)
    if (side(static_cast<int>(i))) field[i] += 100.0;
  for (std::size_t f = 0; f < r.mesh.n_faces(); ++f)
    coupled[f] = side(r.mesh.face_left[f]) == side(r.mesh.face_right[f]);
  LeastSquaresGradient gradient;
  CellStencil stencil;
  stencil.build(r.mesh, r.points, coupled);
  gradient.prepare(r.mesh, r.points, stencil);
  std::vector<double> gx, gy;
  gradient.gradient(r.mesh, stencil, field, gx, gy);
  int checked = 0;
  for (std::size_t c = 0; c < r.mesh.n_cells; ++c) {
    if (gx[c] == 0.0 && gy[c] == 0.0) continue;  // a cell left with collinear neighbours
    EXPECT_NEAR(gx[c], -2.0, 1e-9);
    EXPECT_NEAR(gy[c], 0.5, 1e-9);
    ++checked;
  }
  EXPECT_GT(checked, 1400);
}

TEST(LeastSquaresGradient, NeighboursNearlyOnOneLineGiveTheGradientAlongItAndNoneAcross) {
  // A cell coupled only to its left and right neighbours, both raised by 1e-3 of the spacing:
  // the data fix the gradient along the line and not across it. For f = x^2 the full inverse
  // would give df/dy = h / 1e-3 (1,000 spacings' worth of the field, from the curvature
  // alone); the gradient across must be none, and along the line the centred difference.
  const Domain d{0.0, 1.0, 0.0, 1.0};
  const int n_side = 9;
  const double h = 1.0 / n_side;
  Particles p;
  for (int j = 0; j < n_side; ++j)
    for (int i = 0; i < n_side; ++i) p.add((i + 0.5) * h, (j + 0.5) * h, 0, 0, 1, 1, 1, 0, false);
  const int c = 4 * n_side + 4, left = c - 1, right = c + 1;
  p.y[left] += 1e-3 * h;
  p.y[right] += 1e-3 * h;
  Mesh mesh;
  PointPositions points;
  build_voronoi_mesh(p, d, mesh, points);
  std::vector<std::uint8_t> coupled(mesh.n_faces(), 0);
  for (int k = mesh.cell_face_offset[c]; k < mesh.cell_face_offset[c + 1]; ++k) {
    const int f = mesh.cell_faces[k];
    const int nb = mesh.neighbour(f, c);
    if (nb == left || nb == right) coupled[f] = 1;
  }
  CellStencil stencil;
  stencil.build(mesh, points, coupled);
  LeastSquaresGradient gradient;
  gradient.prepare(mesh, points, stencil);
  std::vector<double> field(mesh.n_points()), gx, gy;
  for (std::size_t i = 0; i < field.size(); ++i) field[i] = points.x[i] * points.x[i];
  gradient.gradient(mesh, stencil, field, gx, gy);
  const double x0 = points.x[c];
  EXPECT_NEAR(gx[c], 2.0 * x0, 1e-3 * 2.0 * x0);  // (f(x0+h) - f(x0-h)) / 2h, along a line 1e-3 off x
  EXPECT_NEAR(gy[c], 0.0, 1e-3 * 2.0 * x0);
}

TEST(BarthJespersen, LeavesLinearFieldsAloneInTheInterior) {
  RandomMesh r(3);
  const CoupledGradient coupled(r);
  const CellStencil& stencil = coupled.stencil;
  const LeastSquaresGradient& gradient = coupled.gradient;
  const auto field = r.sample(linear);
  std::vector<double> gx, gy;
  gradient.gradient(r.mesh, stencil, field, gx, gy);
  // A linear field has no extremum inside the domain: the reconstruction at each face
  // midpoint lies within the neighbours' range unless the face midpoint falls outside the
  // convex hull of the neighbours (possible, but rare, on a random mesh).
  int unlimited = 0;
  for (std::size_t c = 0; c < r.mesh.n_cells; ++c)
    if (barth_jespersen_factor(r.mesh, stencil, field, gx[c], gy[c],
                               static_cast<int>(c), 0.0) == 1.0)
      ++unlimited;
  EXPECT_GT(unlimited, 0.9 * r.mesh.n_cells);
}

TEST(BarthJespersen, LimitedFaceValuesStayWithinNeighbourBounds) {
  RandomMesh r(11);
  // A discontinuous field: a smooth bump plus a step.
  auto field = r.sample(smooth_bump);
  for (std::size_t i = 0; i < field.size(); ++i)
    if (r.points.y[i] > 0.2) field[i] += 1.0;
  const CoupledGradient coupled(r);
  const CellStencil& stencil = coupled.stencil;
  const LeastSquaresGradient& gradient = coupled.gradient;
  std::vector<double> gx, gy;
  gradient.gradient(r.mesh, stencil, field, gx, gy);
  int limited = 0;
  for (std::size_t c = 0; c < r.mesh.n_cells; ++c) {
    const int ci = static_cast<int>(c);
    const double psi = barth_jespersen_factor(r.mesh, stencil, field, gx[c], gy[c], ci, 0.0);
    ASSERT_GE(psi, 0.0);
    ASSERT_LE(psi, 1.0);
    if (psi < 1.0) ++limited;
    double lo = field[c], hi = field[c];
    for (int k = r.mesh.cell_face_offset[c]; k < r.mesh.cell_face_offset[c + 1]; ++k) {
      const double v = field[r.mesh.neighbour(r.mesh.cell_faces[k], ci)];
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
    for (int k = r.mesh.cell_face_offset[c]; k < r.mesh.cell_face_offset[c + 1]; ++k) {
      const int f = r.mesh.cell_faces[k];
      const double value = field[c] + psi * (gx[c] * (r.mesh.face_mid_x[f] - r.points.x[c]) +
                                             gy[c] * (r.mesh.face_mid_y[f] - r.points.y[c]));
      EXPECT_GE(value, lo - 1e-12);
      EXPECT_LE(value, hi + 1e-12);
    }
  }
  EXPECT_GT(limited, 30);  // the step is limited
}

// The smoothness test that spares a velocity component the limiter (docs/method.md,
// "Reconstruction and limiting"): every cell of a linear field is smooth; a field that peaks
// across y = 0 while it rises along x (as a Cartesian velocity component of a converging shell
// does across an axis) is smooth along the ridge, where Barth-Jespersen would cut it; a true
// extremum (the gradient vanishing) and the cells at a step are not smooth.
TEST(GradientSmoothness, LinearAndRidgeFieldsAreSmoothExtremaAndStepsAreNot) {
  RandomMesh r(29);
  const CoupledGradient coupled(r);
  const CellStencil& stencil = coupled.stencil;
  const LeastSquaresGradient& gradient = coupled.gradient;
  auto smooth_cells = [&](const std::vector<double>& field, auto&& counted) {
    std::vector<double> gx, gy;
    gradient.gradient(r.mesh, stencil, field, gx, gy);
    int smooth = 0, cells = 0, limited_smooth = 0;
    for (std::size_t c = 0; c < r.mesh.n_cells; ++c) {
      if (!counted(r.points.x[c], r.points.y[c])) continue;
      const int ci = static_cast<int>(c);
      ++cells;
      if (!gradient_is_smooth(r.mesh, stencil, gx, gy, ci)) continue;
      ++smooth;
      if (barth_jespersen_factor(r.mesh, stencil, field, gx[c], gy[c], ci, 0.0) < 1.0) ++limited_smooth;
    }
    return std::array<int, 3>{smooth, cells, limited_smooth};
  };
  const auto everywhere = [](double, double) { return true; };
  const auto linear_field = smooth_cells(r.sample(linear), everywhere);
  EXPECT_EQ(linear_field[0], linear_field[1]);

  // f = (2 + x)(1 - y^2 / 2): along the ridge |y| < 0.1 every cell is smooth, and the limiter
  // would have cut some of them (faces above and below that overshoot the ridge; 6 of 36).
  const auto ridge = [](double x, double y) { return (2.0 + x) * (1.0 - 0.5 * y * y); };
  const auto on_ridge = smooth_cells(r.sample(ridge), [](double x, double y) {
    return std::abs(y) < 0.1 && x > 0.1 && x < 1.9;
  });
  ASSERT_GT(on_ridge[1], 40);
  EXPECT_EQ(on_ridge[0], on_ridge[1]);
  EXPECT_GE(on_ridge[2], 3);

  // The bump's peak at (1, 0): its gradient vanishes, its neighbours' do not.
  const auto at_peak = smooth_cells(r.sample(smooth_bump), [](double x, double y) {
    return std::hypot(x - 1.0, y) < 0.03;
  });
  ASSERT_GT(at_peak[1], 0);
  EXPECT_EQ(at_peak[0], 0);

  // A step at x = 1: the cells within a spacing of it are not smooth.
  const auto step = [](double x, double) { return x < 1.0 ? 0.0 : 1.0; };
  const auto at_step = smooth_cells(r.sample(step), [](double x, double) { return std::abs(x - 1.0) < 0.03; });
  ASSERT_GT(at_step[1], 10);
  EXPECT_EQ(at_step[0], 0);
}

TEST(GhostValues, MirrorFlipsTheNormalVelocityOnly) {
  RandomMesh r(2);
  std::vector<double> u(r.mesh.n_cells, 1.0), ux, uy;
  extend_to_ghosts(r.mesh, u, MirrorParity::odd_in_x, ux);
  extend_to_ghosts(r.mesh, u, MirrorParity::odd_in_y, uy);
  for (std::size_t g = 0; g < r.mesh.n_ghosts(); ++g) {
    // A walled box: every image is a mirror, and the mirrored axes are the flipped ones.
    EXPECT_EQ(r.mesh.ghost_flip_u[g], r.mesh.ghost_mirror_x[g]);
    EXPECT_EQ(r.mesh.ghost_flip_v[g], r.mesh.ghost_mirror_y[g]);
    EXPECT_EQ(ux[r.mesh.n_cells + g], r.mesh.ghost_flip_u[g] ? -1.0 : 1.0);
    EXPECT_EQ(uy[r.mesh.n_cells + g], r.mesh.ghost_flip_v[g] ? -1.0 : 1.0);
  }
}

}  // namespace
}  // namespace tessera
