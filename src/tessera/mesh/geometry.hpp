#pragma once
// Mesh geometry between rebuilds (docs/method.md, "Vertex motion between rebuilds"): ghost
// positions from their sources, and face lengths, normals, midpoints and cell areas recomputed
// from the vertices (which mesh/vertex_motion.hpp moves).
#include <cstdint>
#include <span>
#include <vector>

#include "tessera/core/particles.hpp"
#include "tessera/mesh/mesh.hpp"

namespace tessera {

// Point positions, particles then ghosts (size mesh.n_points()).
struct PointPositions {
  std::vector<double> x, y;
  std::vector<double> weight;  // the power weight of each point (a ghost: its source's)
};

void update_point_positions(const Particles& particles, const Mesh& mesh, PointPositions& points);
// The power weights of the points (a ghost has its source's), for a build; between builds the
// weights do not change.
void update_point_weights(const Particles& particles, const Mesh& mesh, PointPositions& points);

// 2 V / P, twice the cell's area over its perimeter: the size of cell c (half the spacing on
// square and hexagonal lattices, small on slivers).
double cell_size(const Mesh& mesh, std::size_t c);

// Mesh::cell_touches_ghost from the cells' faces (after a build, or a mesh read back).
void mark_cells_touching_ghosts(Mesh& mesh);

// Face lengths, normals, midpoints and cell areas from the current vertex positions.
// Returns false when the mesh has tangled: a face whose normal no longer points from its left
// point to its right point, or a cell of non-positive area. Cells flagged in may_tangle (one
// flag per cell, or empty for none) carry no fluxes (the kinematic void): a face between two
// of them (or between one and its own mirror image) may invert and their areas may fall to
// zero without tangling the mesh; every face of any other cell must stay valid.
bool compute_face_and_cell_geometry(const PointPositions& points, Mesh& mesh,
                                    std::span<const std::uint8_t> may_tangle = {});

}  // namespace tessera
