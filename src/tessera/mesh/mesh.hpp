#pragma once
// The Voronoi mesh as plain arrays (CGAL stays inside mesh/delaunay_triangulation.cpp).
//
// Points 0..n_cells-1 are the particles, one cell each. Points n_cells..n_points-1 are ghosts,
// images of particles across the box's sides (docs/method.md, "Boundaries"); ghosts have no
// cells. Faces are stored once; face_left is always a real cell, face_right a real cell or a
// ghost: a boundary face (wall or outflow) or, across a periodic seam, the image of the cell on
// the other side (each of the two cells then has its own copy of the face). The unit normal
// points from left to right, and the face runs from vertex a to vertex b counter-clockwise
// around the left cell, so n = (dy, -dx) / length with (dx, dy) = b-a.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "tessera/core/domain.hpp"

namespace tessera {

// How a Voronoi vertex may move between rebuilds.
enum class VertexConstraint : std::uint8_t { free = 0, on_x_wall = 1, on_y_wall = 2, corner = 3 };

struct Mesh {
  std::size_t n_cells = 0;

  // The ghost map. Ghost g is point n_cells + g, the image of particle ghost_source[g]:
  //   x_g = (ghost_mirror_x ? -x_s : x_s) + ghost_shift_x,  and likewise y
  // (a mirror across a side at X has shift 2X; a periodic image is shifted by the box's width).
  // Its velocity is the source's with the components flagged in ghost_flip_u / ghost_flip_v
  // reversed (walls only: an outflow image carries the velocity unchanged). The values of all
  // ghosts are filled through this map in one place (numerics/ghost_values.hpp). A ghost makes
  // faces of kind ghost_boundary (a BoundaryKind) on side ghost_side (a Side; a corner image,
  // whose faces have no length, takes its x side and the strongest of its two kinds).
  std::vector<int> ghost_source;
  std::vector<std::uint8_t> ghost_mirror_x, ghost_mirror_y;
  std::vector<double> ghost_shift_x, ghost_shift_y;
  std::vector<std::uint8_t> ghost_flip_u, ghost_flip_v;
  std::vector<std::uint8_t> ghost_boundary, ghost_side;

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
  // Per cell: one of its faces is with a ghost (a wall, an outflow or a periodic image); the
  // loops that look for boundary faces skip the other cells.
  std::vector<std::uint8_t> cell_touches_ghost;

  // Voronoi vertices. Between rebuilds vertex v sits at sum_j vertex_weight[3v+j] * x(point
  // vertex_point[3v+j]) + vertex_offset: the circumcentre of its Delaunay triangle carried by
  // the affine motion of the triangle's three points, corrected so that its faces move as the
  // fluxes say (docs/method.md, "Vertex motion between rebuilds").
  std::vector<double> vertex_x, vertex_y;
  std::vector<int> vertex_point;       // 3 per vertex
  std::vector<double> vertex_weight;   // 3 per vertex, summing to 1
  // Added to that sum: the corrections that have kept the vertex's faces sweeping the areas
  // their fluxes say since the build (mesh/vertex_motion.hpp); 0 at a build.
  std::vector<double> vertex_offset_x, vertex_offset_y;
  // Per vertex: the lowest vertex joined to it by sliver faces at the build (itself if none);
  // a cluster moves as one (mesh/vertex_motion.hpp).
  std::vector<int> vertex_cluster;
  std::vector<VertexConstraint> vertex_constraint;

  std::size_t n_faces() const { return face_left.size(); }
  std::size_t n_vertices() const { return vertex_x.size(); }
  std::size_t n_ghosts() const { return ghost_source.size(); }
  std::size_t n_points() const { return n_cells + ghost_source.size(); }
  bool is_ghost_face(std::size_t f) const {
    return static_cast<std::size_t>(face_right[f]) >= n_cells;
  }
  // What a ghost face is; interior faces are not asked.
  BoundaryKind ghost_face_kind(std::size_t f) const {
    return static_cast<BoundaryKind>(ghost_boundary[static_cast<std::size_t>(face_right[f]) - n_cells]);
  }
  Side ghost_face_side(std::size_t f) const {
    return static_cast<Side>(ghost_side[static_cast<std::size_t>(face_right[f]) - n_cells]);
  }
  // A face on one of the box's sides (a wall or an outflow): its right point is an image of the
  // left cell itself. A periodic seam face is not one: it joins two cells like an interior face.
  bool is_boundary_face(std::size_t f) const {
    return is_ghost_face(f) && ghost_face_kind(f) != BoundaryKind::periodic;
  }
  bool is_wall_face(std::size_t f) const {
    return is_ghost_face(f) && ghost_face_kind(f) == BoundaryKind::wall;
  }
  // A corner image: the source imaged along both axes (its faces have no length).
  bool is_corner_image(std::size_t g) const {
    return (ghost_mirror_x[g] || ghost_shift_x[g] != 0.0) && (ghost_mirror_y[g] || ghost_shift_y[g] != 0.0);
  }
  // The particle behind point p: itself, or a ghost's source.
  int particle_of(int p) const {
    return static_cast<std::size_t>(p) < n_cells ? p : ghost_source[static_cast<std::size_t>(p) - n_cells];
  }
  // The point on the other side of face f, seen from cell c (a ghost point index for boundary
  // and seam faces: use it for positions and for fields extended to the ghosts).
  int neighbour(std::size_t f, int c) const { return face_left[f] == c ? face_right[f] : face_left[f]; }
  // The particle on the other side of face f, seen from cell c (a seam face's other cell; the
  // cell itself on a boundary face): use it for per-particle arrays.
  int neighbour_particle(std::size_t f, int c) const { return particle_of(neighbour(f, c)); }
  // The vertex where face f starts when walking counter-clockwise around cell c.
  int first_vertex(std::size_t f, int c) const {
    return face_left[f] == c ? face_vertex_a[f] : face_vertex_b[f];
  }
  // +1 when the face normal points out of cell c, -1 when it points in.
  double outward_sign(std::size_t f, int c) const { return face_left[f] == c ? 1.0 : -1.0; }
};

}  // namespace tessera
