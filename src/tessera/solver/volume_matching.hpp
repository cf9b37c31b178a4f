#pragma once
// Power weights that keep each material cell's volume on its thermodynamic volume m / rho
// (docs/method.md, "Cell volumes follow m / rho"). The mesh is the power diagram of the
// particles: the face between points i and j lies where |x - x_i|^2 - w_i = |x - x_j|^2 - w_j,
// at (d^2 + w_i - w_j) / (2 d) from i along their join (d = |x_j - x_i|), so raising w_i by dw
// moves each face of cell i outward by dw / (2 d) and grows the cell by sum_k A_k dw / (2 d_k)
// (A_k the face's area). With every weight 0 it is the paper's Voronoi mesh. Mass never
// crosses a face (section 3.1), so the weights move no mass, momentum or energy: they place
// the faces where the cells' densities say the material is.
#include <vector>

#include "tessera/core/domain.hpp"
#include "tessera/core/particles.hpp"
#include "tessera/mesh/coordinates.hpp"
#include "tessera/mesh/geometry.hpp"
#include "tessera/mesh/mesh.hpp"

namespace tessera {

// Deck table [mesh] (docs/decks.md).
struct VolumeMatchingControl {
  bool enabled = false;  // false: every weight stays 0, the paper's Voronoi mesh
  // Each face stays at least this fraction of its two points' distance from either: every
  // generator stays inside its own power cell (none is empty) and off its faces.
  double face_margin = 0.1;
  // The mesh is built again with the new weights at once when a material cell's |V_ERR| on
  // the mesh just built exceeds this; below it the new weights wait for the next rebuild.
  double rebuild_above = 0.005;
  // Two touching particles of one material closer than this fraction of their size merge at a
  // rebuild (solver/particle_merging.hpp): where they crowd, the margins cap their weights.
  // 0: never.
  double merge_closer_than = 0.0;
};

class VolumeMatching {
 public:
  // New weights for the material particles from the mesh just built: six weighted-Jacobi
  // sweeps of sum_k A_k / (2 d_k) (dw_i - dw_j) = m_i / rho_i - V_i over the material cells (a
  // void particle's weight stays 0; an image across a wall or an outflow has its source's, so
  // that face does not move), each change then limited so that every face keeps its margin.
  // Returns the largest |V_ERR| of a material cell on the mesh as it was built.
  double update_weights(const Mesh& mesh, const PointPositions& points,
                        const Coordinates& coordinates, const VolumeMatchingControl& control,
                        Particles& particles);
  // After update_weights: where a material cell's weight change was cut short by its margins,
  // its void neighbours are moved aside by what is left (toward or away from it, along their
  // join, sharing it by face length; at most a quarter of their cell's size, never out of the
  // domain). Void particles are ours to place (section 3.5). Returns how many moved: the mesh
  // is then built again.
  long move_void_aside(const Mesh& mesh, const PointPositions& points, const Domain& domain,
                       Particles& particles);
  // Before a rebuild: the weights moved back within the margins of the faces of `mesh` at the
  // points' present positions (a cell compressed since the weights were set would otherwise
  // leave a neighbour's power cell empty).
  void keep_margins(const Mesh& mesh, const PointPositions& points,
                    const VolumeMatchingControl& control, Particles& particles);

 private:
  void limit_changes(const Mesh& mesh, const PointPositions& points,
                     const VolumeMatchingControl& control, Particles& particles);
  std::vector<double> coupling_, residual_, diagonal_, change_, next_change_, weight_change_;
  std::vector<double> shortfall_;  // per material cell, move_void_aside
};

}  // namespace tessera
