#pragma once
// What depends on the coordinate system, in one place (in the manner of Athena++'s
// Coordinates): the measures the fluxes and volumes use, the geometric source terms, and the
// out-of-plane strain rate. The operators' face and cell loops go through it and never assume
// a geometry, so the axisymmetric r-z geometry is one more implementation:
//   face area    planar: the face's length (per metre of depth); r-z: length x the radius of
//                its midpoint (per radian)
//   cell volume  planar: the polygon's area; r-z: area x the radius of its centroid
//   sources      planar: none; r-z: the hoop terms p A / r and the hoop stress on the radial
//                momentum
//   strain rate  planar: plane strain, eps_zz = 0; r-z: the hoop rate u_r / r adds to the
//                volumetric rate of eq. (32), and tracelessness gives s_thth = -(s_rr + s_zz)
//                as it gives s_zz in plane strain (strength/yield_criterion.hpp)
// Geometric lengths (cell sizes for the timestep, face lengths for gradient weights, the
// generator velocity) stay lengths in the plane of the mesh in either geometry.
#include <span>

#include "tessera/mesh/mesh.hpp"

namespace tessera {

class Coordinates {
 public:
  virtual ~Coordinates() = default;

  // Area of each face through which the fluxes pass, and volume of each cell (size
  // mesh.n_faces(), mesh.n_cells), for the mesh as it is now.
  virtual std::span<const double> face_area(const Mesh& mesh) const = 0;
  virtual std::span<const double> cell_volume(const Mesh& mesh) const = 0;
  // The area in the plane of the mesh that `volume` fills in cell c (for the timestep, which
  // compares it with the cell's polygon).
  virtual double in_plane_area(const Mesh& mesh, int c, double volume) const = 0;
  // The volumetric strain rate of cell c from its in-plane velocity gradient (eq. 32 with the
  // out-of-plane rate of the geometry).
  virtual double volumetric_strain_rate(int c, double u_x, double v_y) const = 0;
  // Whether the geometry has momentum source terms; when it does, the hydro step adds
  // pressure_source to each cell's force and the strength flux stress_source.
  virtual bool has_momentum_sources() const = 0;
  virtual void pressure_source(const Mesh& mesh, int c, double pressure, double& force_x,
                               double& force_y) const = 0;
  virtual void stress_source(const Mesh& mesh, int c, double s_xx, double s_yy, double s_xy,
                             double& force_x, double& force_y) const = 0;
};

// Plane strain in the x-y plane, per metre of depth.
class PlanarCoordinates final : public Coordinates {
 public:
  std::span<const double> face_area(const Mesh& mesh) const override { return mesh.face_length; }
  std::span<const double> cell_volume(const Mesh& mesh) const override { return mesh.cell_area; }
  double in_plane_area(const Mesh&, int, double volume) const override { return volume; }
  double volumetric_strain_rate(int, double u_x, double v_y) const override { return u_x + v_y; }
  bool has_momentum_sources() const override { return false; }
  void pressure_source(const Mesh&, int, double, double&, double&) const override {}
  void stress_source(const Mesh&, int, double, double, double, double&, double&) const override {}
};

}  // namespace tessera
