#pragma once
// Mesh geometry between rebuilds (NUMERICS section 4): ghost positions from their sources,
// Voronoi vertices carried by the motion of their Delaunay triangles, and face lengths,
// normals, midpoints and cell areas recomputed from the vertices.
#include <vector>

#include "tessera/core/particles.hpp"
#include "tessera/mesh/mesh.hpp"

namespace tessera {

// Point positions, particles then ghosts (size mesh.n_points()).
struct PointPositions {
  std::vector<double> x, y;
};

void update_point_positions(const Particles& particles, const Mesh& mesh, PointPositions& points);

// Moves the vertices with their triangles and recomputes all face and cell geometry.
// Returns false when the mesh has tangled: a face whose normal no longer points from its left
// point to its right point, or a cell of non-positive area. The caller then rebuilds.
bool update_mesh_geometry(const PointPositions& points, Mesh& mesh);

// 2 V / P, twice the cell's area over its perimeter: the size of cell c (half the spacing on
// square and hexagonal lattices, small on slivers).
double cell_size(const Mesh& mesh, std::size_t c);

// Face lengths, normals, midpoints and cell areas from the current vertex positions.
// Returns false on a tangled face or cell, as above.
bool compute_face_and_cell_geometry(const PointPositions& points, Mesh& mesh);

}  // namespace tessera
