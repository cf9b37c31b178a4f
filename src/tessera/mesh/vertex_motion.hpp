#pragma once
// Vertex motion between rebuilds (docs/method.md, "Vertex motion between rebuilds"). Each
// vertex is carried by the affine motion of its Delaunay triangle's three points, then
// corrected so that the faces it bounds sweep, in the step, the area their fluxes give the
// cells' thermodynamic volumes: a face whose normal velocity in the flux was u* (eq. 29) moves
// by dt u* along its normal. The corrections c solve, by two damped block-Jacobi sweeps,
//   min_c  sum_f S_f (n_f . (c_a + c_b) / 2 - r_f)^2 + alpha |c|^2
// over all faces f (vertices a, b), with r_f what the face's affine motion fell short of dt u*,
// so that where the flow is affine (r = 0) it is the affine motion exactly, and elsewhere the
// geometric volume (the polygon's area) keeps to the thermodynamic one m / rho (the volumetric
// error, eq. 46).
#include <cstdint>
#include <span>
#include <vector>

#include "tessera/mesh/geometry.hpp"
#include "tessera/mesh/mesh.hpp"

namespace tessera {

class VertexMotion {
 public:
  // After each build, with the points it was built from: which vertices a sliver face joins
  // (Mesh::vertex_cluster, a face shorter than 1e-3 of its points' distance); they move as one,
  // so that the sliver does not turn over.
  void mesh_built(const PointPositions& points, Mesh& mesh);

  // Moves the vertices to the points' new positions and recomputes the faces and cells
  // (compute_face_and_cell_geometry). face_displacement[f] is how far face f must move along
  // its normal in this step (dt u*); NaN where nothing holds it (a face between void cells, a
  // boundary); empty for the affine motion alone. A wall vertex slides along its wall, a
  // corner vertex stays put. Returns false when the mesh has tangled (see
  // compute_face_and_cell_geometry for may_tangle).
  bool move(const PointPositions& points, std::span<const double> face_displacement,
            std::span<const std::uint8_t> may_tangle, Mesh& mesh);

 private:
  void find_vertex_faces(const Mesh& mesh);
  void correct_toward_fluxes(std::span<const double> face_displacement, Mesh& mesh);

  bool faces_known_ = false;  // the rows below are the mesh's
  std::vector<int> vertex_face_offset_, vertex_faces_;  // compressed rows: each vertex's faces
  std::vector<int> cluster_start_, cluster_members_;    // compressed rows: each cluster's vertices
  std::vector<int> cluster_face_offset_, cluster_faces_; // compressed rows: each cluster's faces
  std::vector<std::uint8_t> cluster_slides_;            // per cluster: free along x (1), y (2)
  std::vector<int> next_;                               // filling the rows
  std::vector<int> slivers_;                            // the faces that are slivers at the build
  std::vector<long> share_start_;                       // gather_in_order's scratch
  std::vector<double> affine_x_, affine_y_;             // per vertex: its affine position
  std::vector<double> affine_step_x_, affine_step_y_;   // and its affine displacement
  std::vector<double> shortfall_;                       // per face: r_f
  std::vector<std::uint8_t> held_;                      // per face: a flux holds it
  std::vector<double> residual_;                        // per face: what is left of r_f
  std::vector<double> entry_x_, entry_y_;               // per cluster face: S_f n_f, or 0
  std::vector<double> cluster_inverse_;                 // per cluster: its normal matrix, inverted
  std::vector<std::uint8_t> held_cluster_;              // per cluster: some face holds it
  std::vector<double> step_x_, step_y_;                 // per vertex: this step's correction
};

}  // namespace tessera
