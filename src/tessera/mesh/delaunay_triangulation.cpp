#include "tessera/mesh/delaunay_triangulation.hpp"

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Regular_triangulation_2.h>
#include <CGAL/Regular_triangulation_face_base_2.h>
#include <CGAL/Regular_triangulation_vertex_base_2.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <atomic>
#include <limits>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "tessera/core/error.hpp"
#include "tessera/core/gather_in_order.hpp"
#include "tessera/core/sort_into_rows.hpp"

namespace tessera {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using BarePoint = Kernel::Point_2;

// The two triangulations: Delaunay's, whose dual is the Voronoi mesh (every weight 0), and the
// regular triangulation of weighted points, whose dual is the power diagram
// (solver/volume_matching.hpp). The repair below is written once for both.
struct Unweighted {
  using Triangulation = CGAL::Delaunay_triangulation_2<
      Kernel, CGAL::Triangulation_data_structure_2<
                  CGAL::Triangulation_vertex_base_with_info_2<int, Kernel>,    // point index
                  CGAL::Triangulation_face_base_with_info_2<int, Kernel>>>;  // triangle index
  using Point = BarePoint;
  static Point point(double x, double y, double) { return Point(x, y); }
  static const BarePoint& bare(const Point& p) { return p; }
  static bool same_weights(const Point*, const Point*) { return true; }
  // Whether s lies inside the circle through p, q, r (counter-clockwise): the edge across from
  // it is not Delaunay. Co-circular points are decided by CGAL's symbolic perturbation.
  static bool in_conflict(const Triangulation& t, const Point& p, const Point& q, const Point& r,
                          const Point& s) {
    return t.side_of_oriented_circle(p, q, r, s, true) == CGAL::ON_POSITIVE_SIDE;
  }
  static bool in_conflict(const Triangulation& t, typename Triangulation::Face_handle f,
                          const Point& s) {
    return t.side_of_oriented_circle(f, s, true) == CGAL::ON_POSITIVE_SIDE;
  }
  static BarePoint centre(const Triangulation&, const Point& a, const Point& b, const Point& c) {
    return CGAL::circumcenter(a, b, c);
  }
  static std::size_t hidden(const Triangulation&) { return 0; }
  static void hidden_points(const Triangulation&, std::vector<int>&) {}
};

struct Weighted {
  using Triangulation = CGAL::Regular_triangulation_2<
      Kernel, CGAL::Triangulation_data_structure_2<
                  CGAL::Triangulation_vertex_base_with_info_2<
                      int, Kernel, CGAL::Regular_triangulation_vertex_base_2<Kernel>>,
                  CGAL::Triangulation_face_base_with_info_2<
                      int, Kernel, CGAL::Regular_triangulation_face_base_2<Kernel>>>>;
  using Point = Kernel::Weighted_point_2;
  static Point point(double x, double y, double w) { return Point(BarePoint(x, y), w); }
  static const BarePoint& bare(const Point& p) { return p.point(); }
  // Equal weights now and before: the power test is then the in-circle test.
  static bool same_weights(const Point* now, const Point* last) {
    for (int k = 1; k < 4; ++k)
      if (now[k].weight() != now[0].weight() || last[k].weight() != last[0].weight()) return false;
    return true;
  }
  // The power test in place of the in-circle test (the regular triangulation's flip condition).
  static bool in_conflict(const Triangulation& t, const Point& p, const Point& q, const Point& r,
                          const Point& s) {
    return t.power_test(p, q, r, s, true) == CGAL::ON_POSITIVE_SIDE;
  }
  static bool in_conflict(const Triangulation& t, typename Triangulation::Face_handle f,
                          const Point& s) {
    return t.power_test(f, s, true) == CGAL::ON_POSITIVE_SIDE;
  }
  static BarePoint centre(const Triangulation& t, const Point& a, const Point& b, const Point& c) {
    return t.weighted_circumcenter(a, b, c);
  }
  static std::size_t hidden(const Triangulation& t) { return t.number_of_hidden_vertices(); }
  // Each hidden point and the finite corners of the triangle it lies hidden in.
  static void hidden_points(const Triangulation& t, std::vector<int>& out) {
    for (auto v = t.hidden_vertices_begin(); v != t.hidden_vertices_end(); ++v) {
      if (v->info() >= 0) out.push_back(v->info());
      const auto f = v->face();
      if (f == nullptr) continue;
      for (int j = 0; j < 3; ++j)
        if (!t.is_infinite(f->vertex(j)) && f->vertex(j)->info() >= 0)
          out.push_back(f->vertex(j)->info());
    }
  }
};

constexpr int kFramePoints = 4;
// Rounds of holding back the corners of triangles that would turn over, and the share of the
// points held, before a fresh build is the cheaper way (each held point is a removal and an
// insertion, dearer than its share of a fresh build).
constexpr int kHoldPasses = 8;
constexpr double kMostHeld = 0.05;

// The frame: a square centred on the box, twelve times its size (beyond any ghost margin up to
// the box's size, so that the frame, and with it the triangulation, stays the same when the
// margin changes a little with the particle count), grown further by a wider margin; as x_min,
// x_max, y_min, y_max.
void frame_around(const Domain& box, double margin, double out[4]) {
  const double size = std::max(box.width(), box.height());
  const double half = 10.0 * size + 2.0 * std::max(margin, size);
  const double cx = 0.5 * (box.x_min + box.x_max), cy = 0.5 * (box.y_min + box.y_max);
  out[0] = cx - half;
  out[1] = cx + half;
  out[2] = cy - half;
  out[3] = cy + half;
}

}  // namespace

template <class Kind>
struct TriangulationState {
  using Delaunay = typename Kind::Triangulation;
  using Point = typename Kind::Point;
  using FaceHandle = typename Delaunay::Face_handle;
  using VertexHandle = typename Delaunay::Vertex_handle;
  Delaunay dt;
  std::vector<std::pair<Point, int>> input;
  // Of the last triangulation: what named its points, its frame, a handle per point.
  std::vector<long> real_ids, ghost_keys;
  double frame[4] = {0.0, 0.0, 0.0, 0.0};
  std::vector<VertexHandle> handle;
  std::vector<FaceHandle> triangles;  // the finite triangles, in the order of out's arrays
  std::vector<FaceHandle> found;             // CGAL's finite faces in its own order
  std::vector<int> triangle_key;  // per found triangle: its lowest point, then its number
  std::vector<int> key_start, found_order, sort_counts;  // numbering them by their lowest point
  bool same_faces = false;  // the last repair left the finite faces as they were (only flips)
  std::vector<double> last_x, last_y, last_w;  // the points' positions and weights
  bool valid = false;
  // Repair work arrays.
  std::vector<VertexHandle> new_handle;
  std::vector<int> new_index;  // per point of the last triangulation: its index now, or -1
  std::vector<std::uint8_t> held;      // per point: moved at the end, one by one
  std::vector<std::uint8_t> inverted;  // per triangle of the last triangulation
  std::vector<std::uint8_t> moved;     // per point of the last triangulation: it moved since
  std::vector<Point> now;              // per point of the last triangulation: where it is now
  // Whether point `last_index` of the last triangulation moved (a held point counts: it will).
  bool moved_point(int last_index) const { return last_index >= 0 && moved[last_index] != 0; }
  std::vector<VertexHandle> leaving;
  std::vector<int> arriving;
  std::vector<std::uint8_t> flip_edge;
  using Edge = std::pair<FaceHandle, int>;  // the edge of a triangle opposite its corner i
  std::vector<Edge> to_test, next_test;      // edges to test, this round and next
  std::vector<std::uint8_t> test_outcome;  // per edge tested: kDelaunay, kToFlip or kFlipped
  std::vector<FaceHandle> test_across;     // per edge to flip: the triangle across it
  std::vector<int> test_quad;              // 4 per edge to flip: its corners' claim slots
  std::vector<std::uint64_t> corner_claim;  // per point (frame points first): the lowest rank claiming it
  static constexpr std::uint8_t kDelaunay = 0, kToFlip = 1, kFlipped = 2;
  static constexpr std::uint64_t kUnclaimed = std::numeric_limits<std::uint64_t>::max();
  // The rank of list position k: a scrambled 32-bit key above, k below (unique).
  static std::uint64_t claim_rank(long k) {
    auto h = static_cast<std::uint32_t>(k);
    h = (h ^ (h >> 16)) * 0x45d9f3bU;  // a 32-bit integer mix (a bijection)
    h = (h ^ (h >> 16)) * 0x45d9f3bU;
    h ^= h >> 16;
    return (static_cast<std::uint64_t>(h) << 32) | static_cast<std::uint32_t>(k);
  }
  std::vector<int> flipped, round_flipped;  // triangles changed by the flips (repeats and -1 allowed)
  std::vector<long> share_start;            // gather_in_order's scratch

  void build_fresh(const PointPositions& points, const double frame_box[4]);
  bool repair(const PointPositions& points, std::span<const long> new_real_ids,
              std::span<const long> new_ghost_keys, const TriangleArrays& last);
  bool restore_delaunay(const TriangleArrays& last);
  VertexHandle insert_point(const PointPositions& points, int i, FaceHandle hint);
  void throw_if_hidden() const;
  Point position(int last_index) const;
  Point last_position(int last_index) const;
  bool same_rectangle(const int corners[4]) const;
  void copy_out(const PointPositions& points, TriangleArrays& out);
  void copy_triangle(long t, TriangleArrays& out) const;
  TriangulationKind triangulate(const PointPositions& points, std::span<const long> new_real_ids,
                                std::span<const long> new_ghost_keys, const Domain& box,
                                double margin, TriangleArrays& out);
};

template <class Kind>
void TriangulationState<Kind>::build_fresh(const PointPositions& points,
                                               const double frame_box[4]) {
  const std::size_t n = points.x.size();
  input.resize(n + kFramePoints);
  for (std::size_t i = 0; i < n; ++i) input[i] = {Kind::point(points.x[i], points.y[i], points.weight[i]), static_cast<int>(i)};
  for (int k = 0; k < kFramePoints; ++k)
    input[n + k] = {Kind::point(frame_box[k & 1], frame_box[2 + (k >> 1)], 0.0), -1 - k};
  dt.clear();
  dt.insert(input.begin(), input.end());
  throw_if_hidden();
  if (dt.number_of_vertices() != n + kFramePoints)
    throw PhysicsError("two particles occupy the same position; the Voronoi mesh is undefined");
  handle.assign(n, VertexHandle());
  for (auto v = dt.finite_vertices_begin(); v != dt.finite_vertices_end(); ++v)
    if (v->info() >= 0) handle[v->info()] = v;
}

// Moves the last triangulation's points to their new places, removes the particles and ghosts
// that left and inserts the ones that came, and flips edges back to Delaunay. False (the
// triangulation is then no longer usable) when a triangle turned over or a flip would be
// ill-posed.
template <class Kind>
bool TriangulationState<Kind>::repair(const PointPositions& points,
                                          std::span<const long> new_real_ids,
                                          std::span<const long> new_ghost_keys,
                                          const TriangleArrays& last) {
  const std::size_t n = points.x.size();
  const std::size_t n_real_last = real_ids.size();
  // Match the last triangulation's points with the new ones: the particles by their ids, then
  // the ghosts by their keys, each list ascending. A last point matched by none is leaving
  // (removed from CGAL's triangulation after the flips), a new point matched by none is
  // arriving (inserted after them).
  new_handle.assign(n, VertexHandle());
  new_index.resize(handle.size());
  leaving.clear();
  arriving.clear();
  const auto match = [&](std::span<const long> last_keys, std::size_t last_first,
                         std::span<const long> new_keys, std::size_t new_first) {
    std::size_t a = 0, b = 0;
    while (a < last_keys.size() || b < new_keys.size()) {
      if (b == new_keys.size() || (a < last_keys.size() && last_keys[a] < new_keys[b])) {
        new_index[last_first + a] = -1;
        leaving.push_back(handle[last_first + a++]);
      } else if (a == last_keys.size() || new_keys[b] < last_keys[a]) {
        arriving.push_back(static_cast<int>(new_first + b++));
      } else {
        new_index[last_first + a] = static_cast<int>(new_first + b);
        new_handle[new_first + b++] = handle[last_first + a++];
      }
    }
  };
  match(real_ids, 0, new_real_ids, 0);
  match(ghost_keys, n_real_last, new_ghost_keys, new_real_ids.size());
  // Each point that comes or goes costs CGAL about what a held point does (below).
  if (static_cast<double>(leaving.size() + arriving.size()) > kMostHeld * static_cast<double>(n))
    return false;
  // Every triangle must still turn counter-clockwise. Where one would turn over, its corners
  // are held where they were (and moved one by one at the end, as CGAL removes and inserts a
  // point), until none would; the points that are leaving stay where they were. The tests read
  // the last triangulation's flat arrays, not CGAL's linked faces.
  held.assign(n, 0);
  const auto n_last = static_cast<long>(handle.size());
  moved.resize(n_last);
  now.resize(n_last);
#pragma omp parallel for schedule(guided)
  for (long p = 0; p < n_last; ++p) {
    const int i = new_index[p];
    moved[p] = i >= 0 && (points.x[i] != last_x[p] || points.y[i] != last_y[p] ||
                          points.weight[i] != last_w[p]);
    now[p] = moved[p] ? Kind::point(points.x[i], points.y[i], points.weight[i]) : last_position(static_cast<int>(p));
  }
  const auto n_triangles = static_cast<long>(triangles.size());
  inverted.assign(n_triangles, 0);
  long n_held = 0;
  for (int pass = 0;; ++pass) {
    bool upright = true;
#pragma omp parallel for schedule(guided) reduction(&& : upright)
    for (long t = 0; t < n_triangles; ++t) {
      const int* c = &last.corner[3 * t];
      const bool ok = !(moved_point(c[0]) || moved_point(c[1]) || moved_point(c[2])) ||
                      CGAL::orientation(Kind::bare(position(c[0])), Kind::bare(position(c[1])),
                                        Kind::bare(position(c[2]))) == CGAL::LEFT_TURN;
      inverted[t] = ok ? 0 : 1;
      upright = upright && ok;
    }
    if (upright) break;
    if (pass == kHoldPasses) return false;
    for (long t = 0; t < n_triangles; ++t) {
      if (!inverted[t]) continue;
      for (int j = 0; j < 3; ++j) {
        const int c = last.corner[3 * t + j];
        if (c >= 0 && new_index[c] >= 0 && !held[new_index[c]]) {
          held[new_index[c]] = 1;
          now[c] = last_position(c);
          ++n_held;
        }
      }
    }
    if (n_held > kMostHeld * static_cast<double>(n)) return false;
  }
  const auto n_points = static_cast<long>(n);
#pragma omp parallel for schedule(guided)
  for (long i = 0; i < n_points; ++i) {
    if (new_handle[i] == VertexHandle()) continue;
    if (!held[i]) new_handle[i]->set_point(Kind::point(points.x[i], points.y[i], points.weight[i]));
  }
  // The flips name each point by its index in the last triangulation (every point of which,
  // the leaving ones too, is still in CGAL's); the new indices come after.
  if (!restore_delaunay(last)) return false;
#pragma omp parallel for schedule(guided)
  for (long i = 0; i < n_points; ++i)
    if (new_handle[i] != VertexHandle()) new_handle[i]->info() = static_cast<int>(i);
  // Flips change faces in place: with no point removed or inserted the finite faces are the
  // same objects as before, in the same order (copy_out keeps their numbers).
  same_faces = leaving.empty() && arriving.empty() && n_held == 0;
  for (const VertexHandle v : leaving) dt.remove(v);
  for (long i = 0; i < n_points; ++i) {
    if (!held[i]) continue;
    dt.remove(new_handle[i]);
    new_handle[i] = insert_point(points, static_cast<int>(i), FaceHandle());
  }
  FaceHandle hint;
  for (const int i : arriving) {
    new_handle[i] = insert_point(points, i, hint);
    hint = new_handle[i]->face();
  }
  handle.swap(new_handle);
  return true;
}

// Inserts point i (near the triangle `hint`, if any). Throws when it coincides with another
// or its power cell is empty.
template <class Kind>
auto TriangulationState<Kind>::insert_point(const PointPositions& points, int i, FaceHandle hint)
    -> VertexHandle {
  const std::size_t before = dt.number_of_vertices();
  const std::size_t before_all = before + Kind::hidden(dt);
  const VertexHandle v = dt.insert(Kind::point(points.x[i], points.y[i], points.weight[i]), hint);
  // A new vertex, visible or hidden at once, is named before any error can name it.
  if (dt.number_of_vertices() + Kind::hidden(dt) == before_all + 1) v->info() = i;
  throw_if_hidden();
  if (dt.number_of_vertices() != before + 1)
    throw PhysicsError("two particles occupy the same position; the Voronoi mesh is undefined");
  return v;
}

template <class Kind>
void TriangulationState<Kind>::throw_if_hidden() const {
  if (Kind::hidden(dt) == 0) return;
  std::vector<int> points;
  Kind::hidden_points(dt, points);
  throw EmptyPowerCell(fmt::format("{} particles' power cells are empty (their weights are "
                                   "too far below their neighbours')",
                                   Kind::hidden(dt)),
                       std::move(points));
}

// Lawson's flips: an edge whose opposite point lies inside the circumcircle of the triangle
// across it is flipped, and the edges around the two new triangles are tested again, until
// none is left (the same in-circle test, with its perturbation of co-circular points, as
// CGAL's insertion). The edges are first tested in threads, then flipped in rounds in threads.
template <class Kind>
bool TriangulationState<Kind>::restore_delaunay(const TriangleArrays& last) {
  const auto n_triangles = static_cast<long>(triangles.size());
  flip_edge.assign(3 * n_triangles, 0);
#pragma omp parallel for schedule(guided)
  for (long t = 0; t < n_triangles; ++t) {
    const int* c = &last.corner[3 * t];
    for (int j = 0; j < 3; ++j) {
      const int g = last.neighbour[3 * t + j];
      if (g < t) continue;  // beyond the frame, or tested from the other side
      const int* d = &last.corner[3 * g];
      const int across = last.neighbour[3 * g] == t ? d[0] : last.neighbour[3 * g + 1] == t ? d[1] : d[2];
      // Four points where they were: the edge was Delaunay and still is. So it is when they are
      // the corners of the same axis-aligned rectangle as before (a square lattice compressed
      // along an axis): exactly co-circular, where CGAL's exact arithmetic would be needed to
      // find the determinant zero and its symbolic perturbation would decide as before.
      if (!(moved_point(c[0]) || moved_point(c[1]) || moved_point(c[2]) || moved_point(across))) continue;
      const int corners[4] = {c[0], c[1], c[2], across};
      if (same_rectangle(corners)) continue;
      if (Kind::in_conflict(dt, position(c[0]), position(c[1]), position(c[2]), position(across)))
        flip_edge[3 * t + j] = 1;
    }
  }
  flipped.clear();
  gather_in_order(
      3 * n_triangles, to_test, share_start, [&](long e) { return flip_edge[e] ? 1L : 0L; },
      [&](long e, Edge* at) {
        const FaceHandle f = triangles[e / 3];
        *at = Edge(f, f->index(triangles[last.neighbour[e]]));
      });
  // Rounds of flips in threads. Each round tests every edge on the list (reading only); an
  // edge to flip claims the four corners of its quadrilateral, the lowest rank winning each
  // corner, and the edges that won all four are flipped together: their quadrilaterals share
  // no point, so no triangle or point is touched by two flips (CGAL's flip changes the two
  // triangles, the links of their two outer neighbours and the two shared corners' faces).
  // The edges around each flip and the edges that lost are tested in the next round. The
  // ranks are the list positions scrambled (Luby's rule: along a chain of neighbouring edges
  // to flip, as a compressed lattice makes, ranks in list order would let one edge win per
  // round; scrambled, a round flips a fixed share of any chain). The lowest-ranked edge always
  // wins, so every round flips; the rounds and what each flips depend on the list alone, not
  // on the thread count.
  corner_claim.assign(handle.size() + kFramePoints, kUnclaimed);
  const auto claim_slot = [](const VertexHandle& v) { return v->info() + kFramePoints; };
  while (!to_test.empty()) {
    const auto n_tests = static_cast<long>(to_test.size());
    test_outcome.assign(n_tests, kDelaunay);
    test_across.resize(n_tests);
    test_quad.resize(4 * n_tests);
    bool well_posed = true;
#pragma omp parallel for schedule(guided) reduction(&& : well_posed)
    for (long k = 0; k < n_tests; ++k) {
      const auto [f, i] = to_test[k];
      const FaceHandle g = f->neighbor(i);
      if (dt.is_infinite(f) || dt.is_infinite(g)) continue;
      if (!Kind::in_conflict(dt, g, f->vertex(i)->point())) continue;
      // A flip needs a strictly convex quadrilateral (always so in a valid triangulation).
      const VertexHandle across = dt.mirror_vertex(f, i);
      const BarePoint& p = Kind::bare(f->vertex(i)->point());
      const BarePoint& q = Kind::bare(across->point());
      if (CGAL::orientation(p, Kind::bare(f->vertex(Delaunay::cw(i))->point()), q) != CGAL::RIGHT_TURN ||
          CGAL::orientation(p, Kind::bare(f->vertex(Delaunay::ccw(i))->point()), q) != CGAL::LEFT_TURN) {
        well_posed = false;
        continue;
      }
      test_outcome[k] = kToFlip;
      test_across[k] = g;
      const VertexHandle quad[4] = {f->vertex(0), f->vertex(1), f->vertex(2), across};
      const std::uint64_t rank = claim_rank(k);
      for (int j = 0; j < 4; ++j) {
        const int slot = claim_slot(quad[j]);
        test_quad[4 * k + j] = slot;
        std::atomic_ref<std::uint64_t> claim(corner_claim[slot]);
        std::uint64_t held_by = claim.load(std::memory_order_relaxed);
        while (rank < held_by && !claim.compare_exchange_weak(held_by, rank, std::memory_order_relaxed)) {
        }
      }
    }
    if (!well_posed) return false;
#pragma omp parallel for schedule(guided)
    for (long k = 0; k < n_tests; ++k) {
      if (test_outcome[k] != kToFlip) continue;
      bool won = true;
      const std::uint64_t rank = claim_rank(k);
      for (int j = 0; j < 4; ++j) won = won && corner_claim[test_quad[4 * k + j]] == rank;
      if (won) test_outcome[k] = kFlipped;
    }
#pragma omp parallel for schedule(guided)
    for (long k = 0; k < n_tests; ++k) {
      if (test_outcome[k] == kFlipped) dt.flip(to_test[k].first, to_test[k].second);
      if (test_outcome[k] == kDelaunay) continue;
      for (int j = 0; j < 4; ++j)
        std::atomic_ref<std::uint64_t>(corner_claim[test_quad[4 * k + j]]).store(kUnclaimed, std::memory_order_relaxed);
    }
    // Next: each edge that lost a corner, and the edges of the two triangles of each flip.
    gather_in_order(
        n_tests, next_test, share_start,
        [&](long k) { return test_outcome[k] == kToFlip ? 1L : test_outcome[k] == kFlipped ? 6L : 0L; },
        [&](long k, Edge* at) {
          if (test_outcome[k] == kToFlip) {
            *at = to_test[k];
            return;
          }
          for (int j = 0; j < 3; ++j) {
            at[j] = Edge(to_test[k].first, j);
            at[3 + j] = Edge(test_across[k], j);
          }
        });
    // The two triangles of each flip and their neighbours (whose links to them changed) change
    // in the flat arrays (-1: beyond the frame); every other triangle keeps its corners and
    // neighbours.
    gather_in_order(
        n_tests, round_flipped, share_start, [&](long k) { return test_outcome[k] == kFlipped ? 8L : 0L; },
        [&](long k, int* at) {
          for (const FaceHandle h : {to_test[k].first, test_across[k]}) {
            *at++ = h->info();
            for (int j = 0; j < 3; ++j) *at++ = dt.is_infinite(h->neighbor(j)) ? -1 : h->neighbor(j)->info();
          }
        });
    flipped.insert(flipped.end(), round_flipped.begin(), round_flipped.end());
    to_test.swap(next_test);
  }
  return true;
}

// Where point `last_index` of the last triangulation was (a frame point: where it always is).
template <class Kind>
auto TriangulationState<Kind>::last_position(int last_index) const -> Point {
  if (last_index < 0) return position(last_index);
  return Kind::point(last_x[last_index], last_y[last_index], last_w[last_index]);
}

// Whether four points are the corners of an axis-aligned rectangle now and were before, each
// at the same corner (lowest or highest x, lowest or highest y). The in-circle determinant of
// such points is exactly zero both times, and the symbolic perturbation that decides for
// co-circular points (CGAL's) depends only on their lexicographic order and the orientations
// of their triples, which the same corners keep.
template <class Kind>
bool TriangulationState<Kind>::same_rectangle(const int corners[4]) const {
  // Which corner of an axis-aligned rectangle each point is (bit 0: highest x, bit 1: highest
  // y), or false when the four are not the corners of one.
  const auto corner_roles = [](const Point p[4], int roles[4]) {
    const double x0 = p[0].x(), y0 = p[0].y();
    int same_x = 0, same_y = 0;
    double x1 = x0, y1 = y0;
    for (int k = 0; k < 4; ++k) {
      if (p[k].x() == x0) ++same_x; else x1 = p[k].x();
      if (p[k].y() == y0) ++same_y; else y1 = p[k].y();
    }
    if (same_x != 2 || same_y != 2) return false;
    for (int k = 0; k < 4; ++k) {
      if (p[k].x() != x0 && p[k].x() != x1) return false;
      if (p[k].y() != y0 && p[k].y() != y1) return false;
      roles[k] = (p[k].x() == std::max(x0, x1) ? 1 : 0) + (p[k].y() == std::max(y0, y1) ? 2 : 0);
    }
    return true;
  };
  Point now_points[4], last_points[4];
  for (int k = 0; k < 4; ++k) {
    now_points[k] = position(corners[k]);
    last_points[k] = last_position(corners[k]);
  }
  if (!Kind::same_weights(now_points, last_points)) return false;
  int now_roles[4], last_roles[4];
  if (!corner_roles(now_points, now_roles) || !corner_roles(last_points, last_roles)) return false;
  return std::equal(now_roles, now_roles + 4, last_roles);
}

// Where point `last_index` of the last triangulation is now (a frame point; a ghost that is
// leaving or a held point: where it was).
template <class Kind>
auto TriangulationState<Kind>::position(int last_index) const -> Point {
  if (last_index < 0) {
    const int k = -1 - last_index;
    return Kind::point(frame[k & 1], frame[2 + (k >> 1)], 0.0);
  }
  return now[last_index];
}

// Triangle t's corners (its lowest point first, then counter-clockwise) and its neighbours
// across the edges opposite them (-1 beyond the frame).
template <class Kind>
void TriangulationState<Kind>::copy_triangle(long t, TriangleArrays& out) const {
  const FaceHandle f = triangles[t];
  int first = 0;
  for (int j = 1; j < 3; ++j)
    if (f->vertex(j)->info() < f->vertex(first)->info()) first = j;
  for (int j = 0; j < 3; ++j) {
    const int k = (first + j) % 3;
    out.corner[3 * t + j] = f->vertex(k)->info();
    const FaceHandle g = f->neighbor(k);
    out.neighbour[3 * t + j] = dt.is_infinite(g) ? -1 : g->info();
  }
}

// CGAL's finite triangles are numbered (collected in one serial pass, sorted by a counting
// sort in threads) and copied into flat arrays in threads
// (reading the triangulation only). After a repair that only flipped edges the triangles keep
// their numbers, and only the flipped ones and their neighbours are copied again. The
// circumcentres are computed from the flat arrays.
template <class Kind>
void TriangulationState<Kind>::copy_out(const PointPositions& points, TriangleArrays& out) {
  const std::size_t n_points = points.x.size();
  if (same_faces) {
    for (const int t : flipped)
      if (t >= 0) copy_triangle(t, out);
  } else {
    // Numbered by their lowest point (a counting sort; frame points count as the highest), so
    // the triangles around consecutive particles are near each other in memory.
    found.clear();
    for (auto f = dt.finite_faces_begin(); f != dt.finite_faces_end(); ++f) found.push_back(f);
    const auto n_found = static_cast<long>(found.size());
    const int n_keys = static_cast<int>(n_points) + 1;
    triangle_key.resize(n_found);
#pragma omp parallel for schedule(guided)
    for (long t = 0; t < n_found; ++t) {
      int key = n_keys - 1;
      for (int j = 0; j < 3; ++j) {
        const int i = found[t]->vertex(j)->info();
        if (i >= 0) key = std::min(key, i);
      }
      triangle_key[t] = key;
    }
    sort_into_rows(n_keys, n_found, [&](long t) { return triangle_key[t]; }, key_start, found_order,
                   sort_counts);
    triangles.resize(n_found);
#pragma omp parallel for schedule(static)
    for (long number = 0; number < n_found; ++number) {
      const int t = found_order[number];
      triangles[number] = found[t];
      triangle_key[t] = static_cast<int>(number);
    }
    // Each face takes its number in CGAL's order (its memory's): no two threads write into
    // one cache line but at the ends of their shares.
#pragma omp parallel for schedule(static)
    for (long t = 0; t < n_found; ++t) found[t]->info() = triangle_key[t];
    out.corner.resize(3 * n_found);
    out.neighbour.resize(3 * n_found);
#pragma omp parallel for schedule(guided)
    for (long t = 0; t < n_found; ++t) copy_triangle(t, out);
  }
  same_faces = false;
  const auto n_triangles = static_cast<long>(triangles.size());
  out.centre_x.resize(n_triangles);
  out.centre_y.resize(n_triangles);
  const auto at = [&](int i) {
    if (i >= 0) return Kind::point(points.x[i], points.y[i], points.weight[i]);
    const int k = -1 - i;
    return Kind::point(frame[k & 1], frame[2 + (k >> 1)], 0.0);
  };
#pragma omp parallel for schedule(guided)
  for (long t = 0; t < n_triangles; ++t) {
    const int* c = &out.corner[3 * t];
    const BarePoint centre = Kind::centre(dt, at(c[0]), at(c[1]), at(c[2]));
    out.centre_x[t] = centre.x();
    out.centre_y[t] = centre.y();
  }
  out.point_triangle.resize(n_points);
  const auto n = static_cast<long>(n_points);
#pragma omp parallel for schedule(guided)
  for (long i = 0; i < n; ++i) out.point_triangle[i] = handle[i]->face()->info();
}

template <class Kind>
TriangulationKind TriangulationState<Kind>::triangulate(const PointPositions& points,
                                                        std::span<const long> new_real_ids,
                                                        std::span<const long> new_ghost_keys,
                                                        const Domain& box, double margin,
                                                        TriangleArrays& out) {
  double new_frame[4];
  frame_around(box, margin, new_frame);
  const bool same_frame = std::equal(new_frame, new_frame + 4, frame);
  const auto strictly_ascending = [](std::span<const long> keys) {
    return std::is_sorted(keys.begin(), keys.end()) &&
           std::adjacent_find(keys.begin(), keys.end()) == keys.end();
  };
  const bool ascending = strictly_ascending(new_real_ids) && strictly_ascending(new_ghost_keys);
  TriangulationKind kind = TriangulationKind::repaired;
  const bool repairable = valid && same_frame && ascending;
  valid = false;  // until this call has finished
  if (!(repairable && repair(points, new_real_ids, new_ghost_keys, out))) {
    kind = TriangulationKind::fresh;
    build_fresh(points, new_frame);
    std::copy(new_frame, new_frame + 4, frame);
  }
  real_ids.assign(new_real_ids.begin(), new_real_ids.end());
  ghost_keys.assign(ascending ? new_ghost_keys.begin() : new_ghost_keys.end(), new_ghost_keys.end());
  copy_out(points, out);
  last_x = points.x;
  last_y = points.y;
  last_w = points.weight;
  valid = ascending;
  return kind;
}

// Both triangulations, and which one made the last mesh.
struct DelaunayTriangulation::State {
  TriangulationState<Unweighted> voronoi;
  TriangulationState<Weighted> power;
};

DelaunayTriangulation::DelaunayTriangulation() : state_(std::make_unique<State>()) {}
DelaunayTriangulation::~DelaunayTriangulation() = default;
DelaunayTriangulation::DelaunayTriangulation(DelaunayTriangulation&&) noexcept = default;
DelaunayTriangulation& DelaunayTriangulation::operator=(DelaunayTriangulation&&) noexcept = default;

// Points with a weight go to the regular triangulation, else to Delaunay's (the same
// triangulation when every weight is 0, at less cost); the other one's last triangulation is
// then stale.
TriangulationKind DelaunayTriangulation::triangulate(const PointPositions& points,
                                                     std::span<const long> real_ids,
                                                     std::span<const long> ghost_keys,
                                                     const Domain& box, double margin,
                                                     TriangleArrays& out) {
  const bool weighted =
      std::any_of(points.weight.begin(), points.weight.end(), [](double w) { return w != 0.0; });
  if (weighted) {
    state_->voronoi.valid = false;
    return state_->power.triangulate(points, real_ids, ghost_keys, box, margin, out);
  }
  state_->power.valid = false;
  return state_->voronoi.triangulate(points, real_ids, ghost_keys, box, margin, out);
}

}  // namespace tessera
