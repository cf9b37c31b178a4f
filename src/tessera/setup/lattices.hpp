#pragma once
// Particle lattices that fill a region's shape: square, hexagonal, square with graded
// spacing, and the circumferential rings of the paper's shell (section 4.2, Fig. 5a).
#include <vector>

#include "tessera/setup/shapes.hpp"

namespace tessera {

enum class Lattice { square, hexagonal, rings, concentric };

// Area of the lattice's unit cell for spacing h: h^2 (square), sqrt(3)/2 h^2 (hexagonal).
double lattice_cell_area(Lattice lattice, double spacing);

// Lattice points over a box. Square: (x_min + (i+1/2) h, y_min + (j+1/2) h). Hexagonal: rows
// y_min + (j+1/2) h sqrt(3)/2, points x_min + (i+1/2) h, odd rows shifted by h/2. Only points
// at least a quarter of a lattice step inside the box are kept, and only those inside the
// window (so that a shape much larger than the domain costs only the domain's points).
std::vector<Point> lattice_points(Lattice lattice, double spacing, const BoundingBox& box,
                                  const BoundingBox& window);

// Where graded rows start: an edge of the box, or its middle line (x_centre: the line x =
// (x_min + x_max)/2, rows growing both ways from it).
enum class BoxEdge { x_min, x_max, y_min, y_max, x_centre, y_centre };

// A square lattice whose spacing grows geometrically away from one edge of the box: row k
// (counted from that edge, k = 0, 1, ...) is h_k = h growth^k thick and holds square cells
// of side h_k, its points at (i + 1/2) h_k along the row from the box's lower corner. As for
// the uniform lattice, a row or point is kept if it lies a quarter of its step inside the box.
struct GradedSpacing {
  double growth = 1.0;  // 1: the uniform square lattice
  BoxEdge from = BoxEdge::y_min;
};

// n_rings x n_per_ring points on an annulus: ring i (from the inside, i = 0 .. n_rings-1) at
// the centre r_i = R0 + (i + 1/2) dr of the i-th of n_rings rings of equal width
// dr = (R1 - R0)/n_rings; its points at angles (j + rotation + i/2) 2 pi / n_per_ring, so
// alternate rings are rotated by half an angular step. The Voronoi faces between two rings of
// equal rotation (e.g. the outermost ring of one ring region and the innermost of the next)
// lie on the common radius: the perpendicular bisector of two points on one ray is tangent to
// the circle midway between them.
struct RingLattice {
  int n_rings = 0;
  int n_per_ring = 0;
  double rotation = 0.0;  // of the innermost ring, in angular steps 2 pi / n_per_ring
};

// A region's lattice points with each point's lattice cell area (its share of the region).
struct LatticeFill {
  std::vector<Point> points;
  std::vector<double> cell_area;  // [m^2]
};

LatticeFill graded_lattice_points(double spacing, const GradedSpacing& grading,
                                  const BoundingBox& box, const BoundingBox& window);
LatticeFill ring_lattice_points(const Annulus& annulus, const RingLattice& rings,
                                const BoundingBox& window);

// Concentric rings filling a disc or an annulus at spacing h, the paper's round projectiles
// (section 4.4: 4,505 particles in one disc): rings of width h from the inner radius R0
// outward (as many as fit, the last widened or narrowed to end at R1: round((R1 - R0)/h)
// rings), ring i at the mid-radius r_i holding n_i = max(3, round(2 pi r_i / h)) points, so
// that the points are about h apart along every ring (on a disc, n_i ~ 2 pi (i + 1/2)); odd
// rings are turned by half their angular step. Each point's lattice cell is its share of its
// ring's area. With growth g > 1 the rings are graded radially: ring i is g^i times as wide as
// the innermost (as many rings as make the widths h, g h, g^2 h, ... add up closest to
// R1 - R0, all scaled to end at R1), and its points are its width apart along it: around a
// body the void coarsens outward.
LatticeFill concentric_lattice_points(const Annulus& annulus, double spacing, double growth,
                                      const BoundingBox& window);

}  // namespace tessera
