#pragma once
// The Voronoi mesh as plain arrays (DESIGN: CGAL stays inside mesh/voronoi_builder.cpp).
//
// Points 0..n_cells-1 are the particles, one cell each. Points n_cells..n_points-1 are mirror
// ghosts of particles across the reflective walls (docs/method.md, "Walls"); ghosts have no cells.
// Faces are stored once; face_left is always a real cell, face_right a real cell or a ghost
// (a wall face). The unit normal points from left to right, and the face runs from vertex a to
// vertex b counter-clockwise around the left cell, so n = (dy, -dx) / length with (dx, dy) = b-a.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace tessera {

// How a Voronoi vertex may move between rebuilds.
enum class VertexConstraint : std::uint8_t { free = 0, on_x_wall = 1, on_y_wall = 2, corner = 3 };

struct Mesh {
  std::size_t n_cells = 0;

  // Ghosts: ghost g is point n_cells + g, the image of particle ghost_source[g] mirrored across
  // x = ghost_mirror_x[g] (when ghost_flip_x) and/or y = ghost_mirror_y[g] (when ghost_flip_y).
  std::vector<int> ghost_source;
  std::vector<std::uint8_t> ghost_flip_x, ghost_flip_y;
  std::vector<double> ghost_mirror_x, ghost_mirror_y;

  // Cells.
  std::vector<double> cell_area;  // geometric volume V_geom [m^2 per metre of depth]

  // Faces.
  std::vector<int> face_left, face_right;
  std::vector<int> face_vertex_a, face_vertex_b;
  std::vector<double> face_length;              // S_k
  std::vector<double> face_normal_x, face_normal_y;
  std::vector<double> face_mid_x, face_mid_y;

  // Cell -> faces, compressed rows: the faces of cell c are
  // cell_faces[cell_face_offset[c] .. cell_face_offset[c+1]), each a face index, in
  // counter-clockwise order around the cell. The cell polygon's vertices, counter-clockwise,
  // are first_vertex(f, c) for f in that order.
  std::vector<int> cell_face_offset, cell_faces;

  // Voronoi vertices. Between rebuilds vertex v sits at sum_j vertex_weight[3v+j] * x(point
  // vertex_point[3v+j]): the circumcentre of its Delaunay triangle carried by the affine motion
  // of the triangle's three points (docs/method.md, "Vertex motion between rebuilds").
  std::vector<double> vertex_x, vertex_y;
  std::vector<int> vertex_point;       // 3 per vertex
  std::vector<double> vertex_weight;   // 3 per vertex, summing to 1
  std::vector<VertexConstraint> vertex_constraint;

  std::size_t n_faces() const { return face_left.size(); }
  std::size_t n_vertices() const { return vertex_x.size(); }
  std::size_t n_ghosts() const { return ghost_source.size(); }
  std::size_t n_points() const { return n_cells + ghost_source.size(); }
  bool is_wall_face(std::size_t f) const {
    return static_cast<std::size_t>(face_right[f]) >= n_cells;
  }
  // The cell on the other side of face f, seen from cell c (a ghost point index for walls).
  int neighbour(std::size_t f, int c) const { return face_left[f] == c ? face_right[f] : face_left[f]; }
  // The vertex where face f starts when walking counter-clockwise around cell c.
  int first_vertex(std::size_t f, int c) const {
    return face_left[f] == c ? face_vertex_a[f] : face_vertex_b[f];
  }
  // +1 when the face normal points out of cell c, -1 when it points in.
  double outward_sign(std::size_t f, int c) const { return face_left[f] == c ? 1.0 : -1.0; }
};

}  // namespace tessera
