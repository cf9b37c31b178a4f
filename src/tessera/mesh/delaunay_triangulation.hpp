#pragma once
// The Delaunay triangulation of the particles and their ghosts (paper section 3.1), kept from
// one mesh rebuild to the next: when the points have moved and only a few came or went, it is
// repaired by edge flips with exact predicates instead of being built again (docs/method.md, "Mesh rebuilds").
// Either way the result is the one Delaunay triangulation of the points, ties between
// co-circular points broken by CGAL's symbolic perturbation, so it does not depend on how it
// was reached. Points with power weights (PointPositions::weight, solver/volume_matching.hpp)
// make the regular triangulation instead, whose dual is their power diagram: the same repair,
// with CGAL's power test in place of the in-circle test; with every weight 0 the Delaunay one,
// which is cheaper. The only translation unit that sees CGAL.
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "tessera/core/domain.hpp"
#include "tessera/core/error.hpp"
#include "tessera/mesh/geometry.hpp"

namespace tessera {

// A particle whose power weight is so far below its neighbours' that its power cell is empty
// (its neighbours moved closer since the weights were set): the caller sets the weights
// again and rebuilds. `points`: the hidden points and the corners of the triangles that hide
// them (point indices, ghosts included), whose weights are the cause.
class EmptyPowerCell : public PhysicsError {
 public:
  EmptyPowerCell(const std::string& message, std::vector<int> points)
      : PhysicsError(message), points(std::move(points)) {}
  std::vector<int> points;
};

// The finite triangles as flat arrays. Corners run counter-clockwise, the smallest index
// first (so a triangle reads the same however it was made); the four frame points that close
// the triangulation far outside the box have negative indices -1..-4.
struct TriangleArrays {
  std::vector<int> corner;                 // 3 per triangle
  std::vector<int> neighbour;              // 3 per triangle: across the edge opposite corner j, -1 beyond the frame
  std::vector<double> centre_x, centre_y;  // circumcentre, from the corners in that order
  std::vector<int> point_triangle;         // per point: a triangle with it as a corner
  std::size_t size() const { return centre_x.size(); }
};

// Where a triangulation came from.
enum class TriangulationKind : std::uint8_t { fresh, repaired };

class DelaunayTriangulation {
 public:
  DelaunayTriangulation();
  ~DelaunayTriangulation();
  DelaunayTriangulation(DelaunayTriangulation&&) noexcept;
  DelaunayTriangulation& operator=(DelaunayTriangulation&&) noexcept;

  // Triangulates points 0..n-1: the first `real_ids.size()` are particles (named by their
  // ids, ascending), the rest ghosts named by `ghost_keys` (ascending). The frame is a square
  // around `box` grown by `margin`, which every point lies inside. The last triangulation is
  // repaired when it had the same frame, when few points (5 %) came or went (particles and
  // ghosts alike, matched by id and key: removed from it or inserted) and when moving its points
  // leaves every triangle counter-clockwise; else it is built afresh. Throws PhysicsError when
  // two points coincide.
  TriangulationKind triangulate(const PointPositions& points, std::span<const long> real_ids,
                                std::span<const long> ghost_keys, const Domain& box, double margin,
                                TriangleArrays& out);

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace tessera
