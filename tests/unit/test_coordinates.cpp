// The coordinate system seam (mesh/coordinates.hpp): the operators take every face area and
// cell volume from the Coordinates they are given. A planar geometry `depth` metres deep
// (areas and volumes `depth` times the planar ones, and so the masses) describes the same
// physics, so the hydro step, the strength flux and the timestep must give the same
// velocities, densities, energies, stresses and step to round-off. An operator that read the
// mesh's lengths or areas directly would be off by the factor `depth`.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include "tessera/diagnostics/volume_error.hpp"
#include "tessera/eos/ideal_gas.hpp"
#include "tessera/eos/stiffened_gas.hpp"
#include "tessera/mesh/coordinates.hpp"
#include "tessera/mesh/voronoi_builder.hpp"
#include "tessera/riemann/riemann_solver.hpp"
#include "tessera/solver/cell_coupling.hpp"
#include "tessera/solver/deviatoric_operator.hpp"
#include "tessera/solver/hydro_operator.hpp"
#include "tessera/solver/thermodynamics.hpp"
#include "tessera/solver/timestep.hpp"
#include "tessera/strength/strength_model.hpp"

namespace tessera {
namespace {

constexpr double kDepth = 3.0;

class DeepPlanarCoordinates final : public Coordinates {
 public:
  std::span<const double> face_area(const Mesh& mesh) const override {
    scaled_area_.resize(mesh.n_faces());
    for (std::size_t f = 0; f < mesh.n_faces(); ++f) scaled_area_[f] = kDepth * mesh.face_length[f];
    return scaled_area_;
  }
  std::span<const double> cell_volume(const Mesh& mesh) const override {
    scaled_volume_.resize(mesh.n_cells);
    for (std::size_t c = 0; c < mesh.n_cells; ++c) scaled_volume_[c] = kDepth * mesh.cell_area[c];
    return scaled_volume_;
  }
  double in_plane_area(const Mesh&, int, double volume) const override { return volume / kDepth; }
  double volumetric_strain_rate(int, double u_x, double v_y) const override { return u_x + v_y; }
  bool has_momentum_sources() const override { return false; }
  void pressure_source(const Mesh&, int, double, double&, double&) const override {}
  void stress_source(const Mesh&, int, double, double, double, double&, double&) const override {}

 private:
  mutable std::vector<double> scaled_area_, scaled_volume_;
};

// A jittered lattice of one material in a smooth, non-uniform state, its masses from the
// given geometry's cell volumes.
struct Patch {
  Particles particles;
  Mesh mesh;
  PointPositions points;
  CellCoupling coupling;
};

Patch make_setup(const MaterialTable& materials, const Coordinates& coordinates, bool strength) {
  Patch s;
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> shake(-0.2, 0.2);
  const int n_side = 14;
  const double h = 1.0 / n_side;
  for (int j = 0; j < n_side; ++j)
    for (int i = 0; i < n_side; ++i) {
      const double x = (i + 0.5 + shake(rng)) * h, y = (j + 0.5 + shake(rng)) * h;
      const double rho = (strength ? 2785.0 : 1.0) * (1.0 + 0.1 * std::sin(3.0 * x + 2.0 * y));
      const double speed = strength ? 50.0 : 0.3;
      s.particles.add(x, y, speed * std::cos(4.0 * y), speed * std::sin(5.0 * x), 0.0, rho,
                      (strength ? 1e4 : 2.0) * (1.0 + 0.2 * x), 0, false);
      if (strength) {
        const std::size_t k = s.particles.size() - 1;
        s.particles.deviatoric_xx[k] = 1e7 * std::cos(2.0 * x);
        s.particles.deviatoric_yy[k] = -0.5e7 * std::sin(3.0 * y);
        s.particles.deviatoric_xy[k] = 0.3e7 * x * y;
      }
    }
  build_voronoi_mesh(s.particles, Domain{0.0, 1.0, 0.0, 1.0}, s.mesh, s.points);
  const std::span<const double> volume = coordinates.cell_volume(s.mesh);
  for (std::size_t i = 0; i < s.particles.size(); ++i)
    s.particles.mass[i] = s.particles.density[i] * volume[i];
  update_equation_of_state(s.particles, materials);
  s.coupling.prepare(s.mesh, s.points, s.particles, false, true);
  return s;
}

void expect_same_state(const Particles& a, const Particles& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_NEAR(b.mass[i], kDepth * a.mass[i], 1e-14 * kDepth * a.mass[i]);
    EXPECT_NEAR(b.density[i], a.density[i], 1e-13 * a.density[i]) << i;
    EXPECT_NEAR(b.internal_energy[i], a.internal_energy[i], 1e-12 * std::abs(a.internal_energy[i])) << i;
    const double speed = std::hypot(a.u[i], a.v[i]) + 1.0;
    EXPECT_NEAR(b.u[i], a.u[i], 1e-12 * speed) << i;
    EXPECT_NEAR(b.v[i], a.v[i], 1e-12 * speed) << i;
    EXPECT_NEAR(b.deviatoric_xx[i], a.deviatoric_xx[i], 1e-12 * 1e7) << i;
    EXPECT_NEAR(b.deviatoric_xy[i], a.deviatoric_xy[i], 1e-12 * 1e7) << i;
  }
}

TEST(Coordinates, TheVolumetricErrorTakesItsVolumesFromTheGeometry) {
  // Masses from the deep geometry's volumes: V_ERR (eq. 46) is zero in it, and a surface cell
  // 10 % too light shows 10 % whichever the depth; read as planar, every cell would be off by
  // the depth.
  Material gas;
  gas.name = "gas";
  gas.eos = std::make_shared<IdealGas>(1.4);
  const MaterialTable materials{gas};
  const DeepPlanarCoordinates deep;
  Patch s = make_setup(materials, deep, false);
  for (const double e : volume_errors(s.mesh, deep, s.particles)) EXPECT_NEAR(e, 0.0, 1e-14);
  s.particles.is_void[0] = 1;  // a free surface around cell 0's neighbours
  const int f = s.mesh.cell_faces[s.mesh.cell_face_offset[0]];
  const int neighbour = s.mesh.neighbour_particle(f, 0);
  s.particles.mass[neighbour] *= 1.0 / 1.1;  // V_thermo = V_geom / 1.1
  EXPECT_NEAR(largest_surface_volume_error(s.mesh, deep, s.particles), 0.1, 1e-13);
  const int other = neighbour == 1 ? 2 : 1;
  EXPECT_NEAR(volume_errors(s.mesh, PlanarCoordinates(), s.particles)[other], 1.0 / kDepth - 1.0, 1e-13);
}

TEST(Coordinates, TheHydroStepAndTheTimestepTakeTheirMeasuresFromTheGeometry) {
  Material gas;
  gas.name = "gas";
  gas.eos = std::make_shared<IdealGas>(1.4);
  gas.hugoniot_slope = 1.2;
  const MaterialTable materials{gas};
  const PlanarCoordinates planar;
  const DeepPlanarCoordinates deep;
  Patch a = make_setup(materials, planar, false), b = make_setup(materials, deep, false);
  const StableStep step_a = cfl_timestep(a.mesh, planar, a.particles, a.particles.sound_speed, 0.4, false);
  const StableStep step_b = cfl_timestep(b.mesh, deep, b.particles, b.particles.sound_speed, 0.4, false);
  EXPECT_NEAR(step_b.dt, step_a.dt, 1e-14 * step_a.dt);
  HydroOperator hydro_a(make_riemann_solver("dukowicz"), Reconstruction::muscl);
  HydroOperator hydro_b(make_riemann_solver("dukowicz"), Reconstruction::muscl);
  for (int k = 0; k < 3; ++k) {
    hydro_a.apply(step_a.dt, a.mesh, a.points, a.coupling, planar, materials, a.particles);
    hydro_b.apply(step_a.dt, b.mesh, b.points, b.coupling, deep, materials, b.particles);
    update_equation_of_state(a.particles, materials);
    update_equation_of_state(b.particles, materials);
  }
  expect_same_state(a.particles, b.particles);
  EXPECT_GT(std::abs(a.particles.u[20] - 0.3 * std::cos(4.0 * a.particles.y[20])), 1e-6);  // it moved
}

TEST(Coordinates, TheStrengthFluxTakesItsFaceAreasFromTheGeometry) {
  Material aluminium;
  aluminium.name = "aluminium";
  aluminium.eos = std::make_shared<StiffenedGas>(2785, 5328, 2.0, 1.338, -1e300);
  aluminium.hugoniot_slope = 1.338;
  aluminium.strength = std::make_shared<ElasticPerfectlyPlastic>(2.76e10, 1e12);  // elastic
  const MaterialTable materials{aluminium};
  const PlanarCoordinates planar;
  const DeepPlanarCoordinates deep;
  Patch a = make_setup(materials, planar, true), b = make_setup(materials, deep, true);
  std::vector<double> face_velocity(a.mesh.n_faces(), 0.0);
  for (std::size_t f = 0; f < a.mesh.n_faces(); ++f)
    face_velocity[f] = 0.5 * (a.particles.u[a.mesh.face_left[f]] * a.mesh.face_normal_x[f] +
                              a.particles.v[a.mesh.face_left[f]] * a.mesh.face_normal_y[f]);
  const std::vector<std::uint8_t> no_parting(a.mesh.n_faces(), 0);
  DeviatoricOperator deviatoric_a, deviatoric_b;
  const double dt = 1e-7;
  for (int k = 0; k < 3; ++k) {
    deviatoric_a.apply(dt, a.mesh, a.points, a.coupling, planar, materials, face_velocity, no_parting, a.particles);
    deviatoric_b.apply(dt, b.mesh, b.points, b.coupling, deep, materials, face_velocity, no_parting, b.particles);
  }
  expect_same_state(a.particles, b.particles);
}

}  // namespace
}  // namespace tessera
