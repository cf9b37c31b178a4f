#include "tessera/mesh/voronoi_builder.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <tuple>
#include <vector>

#include <fmt/format.h>

#include "tessera/core/error.hpp"
#include "tessera/core/first_index.hpp"
#include "tessera/mesh/delaunay_triangulation.hpp"
#include "tessera/mesh/geometry.hpp"

namespace tessera {

namespace {

// Corners of a triangle counter-clockwise: the next and the previous (CGAL's ccw and cw).
constexpr int next_corner(int j) { return j == 2 ? 0 : j + 1; }
constexpr int previous_corner(int j) { return j == 0 ? 2 : j - 1; }

// A Voronoi edge shorter than this fraction of its Delaunay edge is a co-circular artefact.
constexpr double kDegenerateEdgeFraction = 1e-9;
// A vertex closer to a wall than this fraction of the spacing is on the wall.
constexpr double kWallSnapFraction = 1e-9;
// First ghost band, in particle spacings; doubled until every real cell closes in the box.
constexpr double kInitialBandSpacings = 3.0;

struct UnionFind {
  std::vector<int> parent;
  int find(int a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  }
  void unite(int a, int b) {
    a = find(a);
    b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
};

// One axis's images of a coordinate: none, or across the low or the high side.
struct AxisImage {
  bool mirror = false;
  double shift = 0.0;
  bool flip = false;  // the velocity component along the axis reverses (a wall)
  BoundaryKind kind = BoundaryKind::wall;
  Side side = Side::x_min;
};

// The image across `side` (at `position`) of an axis whose length is `length`: a mirror for a
// wall or an outflow, a translation by the length for a periodic pair (onto the far side).
AxisImage image_across(const Domain& d, Side side, double position, double length, bool low) {
  const BoundaryKind kind = d.kind(side);
  if (kind == BoundaryKind::periodic) {
    // The image of a particle near the low side lies beyond the high one, and its faces there.
    const auto axis_base = static_cast<int>(side) & ~1;
    return {false, low ? length : -length, false, kind, static_cast<Side>(axis_base + (low ? 1 : 0))};
  }
  return {true, 2.0 * position, kind == BoundaryKind::wall, kind, side};
}

// The stronger of two kinds, for a corner image (its faces have no length).
BoundaryKind stronger(BoundaryKind a, BoundaryKind b) {
  auto rank = [](BoundaryKind k) { return k == BoundaryKind::wall ? 2 : k == BoundaryKind::outflow ? 1 : 0; };
  return rank(a) >= rank(b) ? a : b;
}

void clear_ghosts(Mesh& mesh) {
  for (auto* a : {&mesh.ghost_mirror_x, &mesh.ghost_mirror_y, &mesh.ghost_flip_u, &mesh.ghost_flip_v,
                  &mesh.ghost_boundary, &mesh.ghost_side})
    a->clear();
  mesh.ghost_source.clear();
  mesh.ghost_shift_x.clear();
  mesh.ghost_shift_y.clear();
}

void add_ghost(Mesh& mesh, int source, const AxisImage* x, const AxisImage* y) {
  mesh.ghost_source.push_back(source);
  mesh.ghost_mirror_x.push_back(x && x->mirror ? 1 : 0);
  mesh.ghost_mirror_y.push_back(y && y->mirror ? 1 : 0);
  mesh.ghost_shift_x.push_back(x ? x->shift : 0.0);
  mesh.ghost_shift_y.push_back(y ? y->shift : 0.0);
  mesh.ghost_flip_u.push_back(x && x->flip ? 1 : 0);
  mesh.ghost_flip_v.push_back(y && y->flip ? 1 : 0);
  const BoundaryKind kind = x && y ? stronger(x->kind, y->kind) : x ? x->kind : y->kind;
  mesh.ghost_boundary.push_back(static_cast<std::uint8_t>(kind));
  mesh.ghost_side.push_back(static_cast<std::uint8_t>(x ? x->side : y->side));
}

// The images of every particle within `band` of a side: mirrors across walls and outflows,
// translations across periodic pairs, and the products of the two axes' images at the corners
// (docs/method.md, "Boundaries"). Each ghost is named by a key, 8 x its source's id + which of
// the source's (up to eight) images it is: ascending (ids ascend with the index), and the same
// for the same image next time, when particles before it have come or gone.
void make_ghosts(const Particles& p, const Domain& d, double band, Mesh& mesh,
                 std::vector<long>& keys) {
  clear_ghosts(mesh);
  keys.clear();
  const AxisImage x_images[2] = {image_across(d, Side::x_min, d.x_min, d.width(), true),
                                 image_across(d, Side::x_max, d.x_max, d.width(), false)};
  const AxisImage y_images[2] = {image_across(d, Side::y_min, d.y_min, d.height(), true),
                                 image_across(d, Side::y_max, d.y_max, d.height(), false)};
  for (std::size_t i = 0; i < p.size(); ++i) {
    const bool near_x[2] = {p.x[i] - d.x_min < band, d.x_max - p.x[i] < band};
    const bool near_y[2] = {p.y[i] - d.y_min < band, d.y_max - p.y[i] < band};
    if (!(near_x[0] || near_x[1] || near_y[0] || near_y[1])) continue;
    const int s = static_cast<int>(i);
    // (This order of the images keeps the triangulation of co-circular lattices as it was.)
    const long key = 8L * p.id[i];
    for (int a = 0; a < 2; ++a) {
      if (near_x[a]) {
        add_ghost(mesh, s, &x_images[a], nullptr);
        keys.push_back(key + 4 * a);
      }
      if (near_y[a]) {
        add_ghost(mesh, s, nullptr, &y_images[a]);
        keys.push_back(key + 4 * a + 1);
      }
      for (int b = 0; b < 2; ++b)
        if (near_x[a] && near_y[b]) {
          add_ghost(mesh, s, &x_images[a], &y_images[b]);
          keys.push_back(key + 4 * a + 2 + b);
        }
    }
  }
}

// Inside the box: strictly between the sides of a wall or outflow axis (a particle on such a
// side has no cell), in [low, high) along a periodic axis (the caller wraps the positions).
bool inside(const Domain& d, double x, double y) {
  const bool in_x = d.periodic_x() ? x >= d.x_min && x < d.x_max : x > d.x_min && x < d.x_max;
  const bool in_y = d.periodic_y() ? y >= d.y_min && y < d.y_max : y > d.y_min && y < d.y_max;
  return in_x && in_y;
}

// Where a particle squeezed onto a wall came from, and what helps (docs/method.md, "Particle
// motion"): a particle moves toward a wall by at most half its distance from it in a step, so
// it reaches the wall only by being pressed against it step after step.
constexpr const char* kSqueezedOntoWall =
    "it was squeezed onto the wall over many steps, its cell crushed between its neighbours "
    "and the wall (seen where a strong shock strikes a hexagonal lattice at a wall, in flow "
    "into a corner, and where a shock runs into gas near vacuum by a wall: docs/method.md, "
    "\"Particle motion\", known limits); a square lattice next to a wall that a shock strikes "
    "square-on holds at any Mach number";

// The first particle (by index, whatever the thread count) outside the domain is named.
void check_inside(const Particles& p, const Domain& d) {
  const auto n = static_cast<long>(p.size());
  const long first_outside = first_index_where(n, [&](long i) { return !inside(d, p.x[i], p.y[i]); });
  if (first_outside == n) return;
  const auto i = static_cast<std::size_t>(first_outside);
  const NearestSide nearest = d.nearest_side(p.x[i], p.y[i]);
  const bool on_wall = nearest.distance == 0.0;
  throw PhysicsError(fmt::format(
      "{} {} (material index {}) at ({:.6g}, {:.6g}) m, moving at ({:.6g}, {:.6g}) m/s, "
      "is {}: {}",
      p.is_void[i] ? "void particle" : "particle", i, p.material[i], p.x[i], p.y[i], p.u[i],
      p.v[i],
      on_wall ? fmt::format("on the wall {}", side_name(nearest.side))
              : fmt::format("outside the domain [{:.6g}, {:.6g}] x [{:.6g}, {:.6g}] m", d.x_min,
                            d.x_max, d.y_min, d.y_max),
      on_wall ? kSqueezedOntoWall
           : "it crossed a wall in one step; lower run.cfl or rebuild the mesh more often "
             "(run.mesh_rebuild_every)"));
}

// Barycentric coordinates of point (px, py) in the triangle of points a, b, c.
void barycentric(const PointPositions& pts, int a, int b, int c, double px, double py,
                 double out[3]) {
  const double ax = pts.x[a], ay = pts.y[a], bx = pts.x[b], by = pts.y[b];
  const double cx = pts.x[c], cy = pts.y[c];
  const double area2 = (bx - ax) * (cy - ay) - (cx - ax) * (by - ay);
  out[0] = ((bx - px) * (cy - py) - (cx - px) * (by - py)) / area2;
  out[1] = ((cx - px) * (ay - py) - (ax - px) * (cy - py)) / area2;
  out[2] = 1.0 - out[0] - out[1];
}

class Builder {
 public:
  void bind(const Particles& p, const Domain& d, Mesh& m, PointPositions& pts) {
    particles_ = &p;
    domain_ = &d;
    mesh_ = &m;
    points_ = &pts;
  }

  // One attempt with the given ghost band; false when some real cell is not closed inside the
  // box (the band was too thin).
  bool attempt(double band);
  TriangulationKind last_kind() const { return kind_; }

 private:
  bool triangulate(double band);
  void merge_degenerate_vertices();
  void number_vertices_and_faces();
  void fill_vertices();
  bool cells_inside_box(double band) const;
  // The corner of triangle t that is point p (p is one of its corners).
  int corner_index(int t, int p) const {
    const int* c = &tri_.corner[3 * static_cast<std::size_t>(t)];
    return c[0] == p ? 0 : c[1] == p ? 1 : 2;
  }
  // The edge of triangle t shared with its neighbour u.
  int edge_towards(int t, int u) const {
    const int* n = &tri_.neighbour[3 * static_cast<std::size_t>(t)];
    return n[0] == u ? 0 : n[1] == u ? 1 : 2;
  }
  // An order of the points that does not depend on how the ghosts were numbered: the
  // particles by index, then the ghosts by key.
  long rank(int point) const {
    const auto n = static_cast<long>(mesh_->n_cells);
    return point < n ? point : n + ghost_key_[static_cast<std::size_t>(point - n)];
  }
  // Each real point's ring of triangles, counter-clockwise from its first face.
  int ring_length(int i) const;
  void write_ring(int i);

  // The problem being meshed, bound for one build.
  const Particles* particles_ = nullptr;
  const Domain* domain_ = nullptr;
  Mesh* mesh_ = nullptr;
  PointPositions* points_ = nullptr;
  DelaunayTriangulation triangulation_;
  TriangulationKind kind_ = TriangulationKind::fresh;
  TriangleArrays tri_;
  std::vector<long> ghost_key_;
  std::vector<std::uint8_t> degenerate_edge_;   // 3 per triangle
  std::vector<std::uint8_t> degenerate_count_;  // per triangle: its degenerate edges
  std::vector<int> in_larger_set_;              // triangles in merged sets of three or more
  UnionFind merged_;
  std::vector<int> root_;                // per triangle: its merged set's root
  std::vector<int> representative_;      // per root: the triangle that places its vertex
  std::vector<int> owner_;               // per root: the lowest real point among its corners
  std::vector<int> vertex_of_root_;      // per root: its Voronoi vertex
  std::vector<int> vertex_triangle_;     // per Voronoi vertex: its representative triangle
  std::vector<int> face_of_edge_;        // 3 per triangle: mesh face across edge i, or -1
  // The rings, compressed rows over the real points: triangle, corner of the point in it, and
  // what the ring position makes (kFace: a face, kOwnedFace: made here, kOwnedVertex: the
  // vertex of its triangle is numbered here).
  std::vector<int> ring_offset_, ring_triangle_;
  std::vector<std::uint8_t> ring_corner_, ring_role_;
  // Per real point: the faces and vertices it numbers and the faces of its cell, then (made
  // offsets by prefix sums) the first face and vertex it numbers.
  std::vector<int> faces_made_, vertices_made_, cell_face_count_;
  static constexpr std::uint8_t kFace = 1, kOwnedFace = 2, kOwnedVertex = 4;
  double spacing_ = 0.0;
};

bool Builder::attempt(double band) {
  const auto n = particles_->size();
  mesh_->n_cells = n;
  make_ghosts(*particles_, *domain_, band, *mesh_, ghost_key_);
  update_point_positions(*particles_, *mesh_, *points_);
  update_point_weights(*particles_, *mesh_, *points_);
  spacing_ = std::sqrt(domain_->area() / static_cast<double>(n));
  if (!triangulate(band)) return false;
  merge_degenerate_vertices();
  number_vertices_and_faces();
  fill_vertices();
  if (!compute_face_and_cell_geometry(*points_, *mesh_)) {
    // Name the first cell that came out inverted: its particle and where.
    std::string where;
    // A particle a millionth of the spacing from a wall: its faces with its own images are
    // round-off, and it is the cause.
    for (std::size_t c = 0; c < mesh_->n_cells && where.empty(); ++c) {
      const NearestSide nearest = domain_->nearest_side(points_->x[c], points_->y[c]);
      if (nearest.distance >= 0.0 && nearest.distance <= 1e-6 * spacing_)
        where = fmt::format(": {} {} (material index {}) at ({:.6g}, {:.6g}) m is {:.3g} of the "
                            "spacing from the wall {}: {}",
                            particles_->is_void[c] ? "void particle" : "particle", c,
                            particles_->material[c], points_->x[c], points_->y[c],
                            nearest.distance / spacing_, side_name(nearest.side),
                            kSqueezedOntoWall);
    }
    for (std::size_t c = 0; c < mesh_->n_cells && where.empty(); ++c)
      if (!(mesh_->cell_area[c] > 0.0))
        where = fmt::format(": the cell of {} {} at ({:.6g}, {:.6g}) m has area {:.3g} m^2",
                            particles_->is_void[c] ? "void particle" : "particle", c,
                            points_->x[c], points_->y[c], mesh_->cell_area[c]);
    for (std::size_t f = 0; f < mesh_->n_faces() && where.empty(); ++f) {
      const int l = mesh_->face_left[f], r = mesh_->face_right[f];
      const double dx = mesh_->vertex_x[mesh_->face_vertex_b[f]] - mesh_->vertex_x[mesh_->face_vertex_a[f]];
      const double dy = mesh_->vertex_y[mesh_->face_vertex_b[f]] - mesh_->vertex_y[mesh_->face_vertex_a[f]];
      if (!(dy * (points_->x[r] - points_->x[l]) - dx * (points_->y[r] - points_->y[l]) > 0.0))
        where = fmt::format(": the face between points {} and {} at ({:.6g}, {:.6g}) and "
                            "({:.6g}, {:.6g}) m is turned over",
                            l, r, points_->x[l], points_->y[l], points_->x[r], points_->y[r]);
    }
    throw PhysicsError("the Voronoi mesh built from the particles is invalid" + where);
  }
  return cells_inside_box(band);
}

// The triangulation of particles and ghosts (repaired from the last one when it can be). No
// particle may touch the frame far outside: its cell would not be closed by ghosts.
bool Builder::triangulate(double band) {
  kind_ = triangulation_.triangulate(*points_, particles_->id, ghost_key_, *domain_, band, tri_);
  const auto n_triangles = static_cast<long>(tri_.size());
  const int n_cells = static_cast<int>(mesh_->n_cells);
  bool closed = true;
#pragma omp parallel for schedule(guided) reduction(&& : closed)
  for (long t = 0; t < n_triangles; ++t) {
    const int* c = &tri_.corner[3 * t];
    // The smallest index comes first: a frame point, if the triangle has one.
    closed = closed && !(c[0] < 0 && ((c[1] >= 0 && c[1] < n_cells) || (c[2] >= 0 && c[2] < n_cells)));
  }
  return closed;
}

// Co-circular points (square lattices) give triangles with one circumcentre: merge them into
// one Voronoi vertex so no zero-length face is made. Each merged set's vertex is placed by its
// triangle with the smallest corners, so it does not depend on how CGAL stored the triangles,
// and the set is named by its lowest triangle index. The edges are tested in threads, from
// both sides; a pair of triangles (the two halves of a lattice square, nearly every set) is
// merged there too, and only larger sets are merged serially.
void Builder::merge_degenerate_vertices() {
  const auto n_triangles = static_cast<long>(tri_.size());
  const auto n_cells = static_cast<int>(mesh_->n_cells);
  degenerate_edge_.resize(3 * n_triangles);
  degenerate_count_.resize(n_triangles);
  root_.resize(n_triangles);
  representative_.resize(n_triangles);
  owner_.resize(n_triangles);
  // A real point's own triangles have it (or a lower real point) first.
  const auto lowest_real = [&](long t) {
    const int c = tri_.corner[3 * t];
    return c >= 0 && c < n_cells ? c : n_cells;
  };
  const auto corners = [&](long t) {
    const int* c = &tri_.corner[3 * t];
    return std::make_tuple(c[0], c[1], c[2]);
  };
  const auto partner = [&](long t) {
    for (int i = 0; i < 3; ++i)
      if (degenerate_edge_[3 * t + i]) return static_cast<long>(tri_.neighbour[3 * t + i]);
    return t;
  };
  bool any_larger_set = false;
#pragma omp parallel for schedule(guided) reduction(|| : any_larger_set)
  for (long t = 0; t < n_triangles; ++t) {
    int count = 0;
    for (int i = 0; i < 3; ++i) {
      std::uint8_t degenerate = 0;
      const int g = tri_.neighbour[3 * t + i];
      const int va = tri_.corner[3 * t + previous_corner(i)], vb = tri_.corner[3 * t + next_corner(i)];
      // Not beyond the frame, not on the frame, not between two ghosts (no face of a real cell).
      if (g >= 0 && va >= 0 && vb >= 0 && !(va >= n_cells && vb >= n_cells)) {
        const double ex = points_->x[va] - points_->x[vb], ey = points_->y[va] - points_->y[vb];
        const double dx = tri_.centre_x[t] - tri_.centre_x[g];
        const double dy = tri_.centre_y[t] - tri_.centre_y[g];
        degenerate = dx * dx + dy * dy <
                     kDegenerateEdgeFraction * kDegenerateEdgeFraction * (ex * ex + ey * ey);
      }
      degenerate_edge_[3 * t + i] = degenerate;
      count += degenerate;
    }
    degenerate_count_[t] = static_cast<std::uint8_t>(count);
    any_larger_set = any_larger_set || count > 1;
  }
#pragma omp parallel for schedule(guided)
  for (long t = 0; t < n_triangles; ++t) {
    long root = t;
    representative_[t] = static_cast<int>(t);
    owner_[t] = lowest_real(t);
    if (degenerate_count_[t] == 1) {
      const long g = partner(t);
      if (degenerate_count_[g] == 1) {  // a pair: named by its lower triangle, which sets it
        root = std::min(t, g);
        if (root == t) {
          representative_[t] = static_cast<int>(corners(g) < corners(t) ? g : t);
          owner_[t] = std::min(lowest_real(t), lowest_real(g));
        }
      }
    }
    root_[t] = static_cast<int>(root);
  }
  if (!any_larger_set) return;
  // The larger sets: every triangle with two degenerate edges or more, and its partners.
  in_larger_set_.clear();
  for (long t = 0; t < n_triangles; ++t)
    if (degenerate_count_[t] > 1 || (degenerate_count_[t] == 1 && degenerate_count_[partner(t)] > 1))
      in_larger_set_.push_back(static_cast<int>(t));
  merged_.parent.resize(n_triangles);
  for (const int t : in_larger_set_) merged_.parent[t] = t;
  for (const int t : in_larger_set_)
    for (int i = 0; i < 3; ++i)
      if (degenerate_edge_[3 * t + i]) merged_.unite(t, tri_.neighbour[3 * t + i]);
  for (const int t : in_larger_set_) {  // ascending: a root comes before the rest of its set
    const int root = merged_.find(t);
    root_[t] = root;
    if (root == t) continue;
    if (corners(t) < corners(representative_[root])) representative_[root] = t;
    owner_[root] = std::min(owner_[root], lowest_real(t));
  }
}

int Builder::ring_length(int i) const {
  const int first = tri_.point_triangle[static_cast<std::size_t>(i)];
  int t = first, m = 0;
  do {
    t = tri_.neighbour[3 * t + next_corner(corner_index(t, i))];
    ++m;
  } while (t != first);
  return m;
}

// Walks point i's triangles counter-clockwise; consecutive triangles t_k, t_k+1 share the
// Delaunay edge (i, w) whose dual Voronoi edge runs from vertex(t_k) to vertex(t_k+1). The ring
// is stored from the face towards the lowest-ranked neighbour, with what each position makes.
void Builder::write_ring(int i) {
  const auto n = static_cast<std::size_t>(i);
  const int begin = ring_offset_[n], m = ring_offset_[n + 1] - begin;
  const int first = tri_.point_triangle[n];
  int t = first, start = 0;
  long lowest = 0;
  bool found = false;
  for (int s = 0; s < m; ++s) {
    const int k = corner_index(t, i);
    const int next = tri_.neighbour[3 * t + next_corner(k)];
    if (root_[t] != root_[next]) {
      const long r = rank(tri_.corner[3 * t + previous_corner(k)]);
      if (!found || r < lowest) {
        found = true;
        lowest = r;
        start = s;
      }
    }
    ring_triangle_[begin + s] = t;  // in walk order for now
    ring_corner_[begin + s] = static_cast<std::uint8_t>(k);
    t = next;
  }
  std::rotate(ring_triangle_.begin() + begin, ring_triangle_.begin() + begin + start,
              ring_triangle_.begin() + begin + m);
  std::rotate(ring_corner_.begin() + begin, ring_corner_.begin() + begin + start,
              ring_corner_.begin() + begin + m);
  int faces = 0, vertices = 0, cell_faces = 0;
  for (int s = 0; s < m; ++s) {
    const int tri = ring_triangle_[begin + s], k = ring_corner_[begin + s];
    const int next = tri_.neighbour[3 * tri + next_corner(k)];
    std::uint8_t role = 0;
    if (root_[tri] != root_[next]) {
      role |= kFace;
      const int w = tri_.corner[3 * tri + previous_corner(k)];
      if (w > i) role |= kOwnedFace;  // (a ghost's index is above every particle's)
    }
    // The vertex of the ring's first triangle of a merged set whose lowest real corner is i.
    const int root = root_[tri];
    bool first_of_set = owner_[root] == i;
    for (int q = 0; q < s && first_of_set; ++q) first_of_set = root_[ring_triangle_[begin + q]] != root;
    if (first_of_set) role |= kOwnedVertex;
    ring_role_[begin + s] = role;
    cell_faces += role & kFace ? 1 : 0;
    faces += role & kOwnedFace ? 1 : 0;
    vertices += first_of_set ? 1 : 0;
  }
  faces_made_[n] = faces;
  vertices_made_[n] = vertices;
  cell_face_count_[n] = cell_faces;
}

// Numbers faces and vertices in the order a walk over the particles, each around its ring,
// first meets them, so the mesh is a function of the points alone; the walks run in threads,
// each particle numbering what it is the first to meet (prefix sums give the offsets).
void Builder::number_vertices_and_faces() {
  const auto n = static_cast<long>(mesh_->n_cells);
  ring_offset_.resize(n + 1);
  ring_offset_[0] = 0;
#pragma omp parallel for schedule(guided)
  for (long i = 0; i < n; ++i) ring_offset_[i + 1] = ring_length(static_cast<int>(i));
  for (long i = 0; i < n; ++i) ring_offset_[i + 1] += ring_offset_[i];
  ring_triangle_.resize(ring_offset_[n]);
  ring_corner_.resize(ring_offset_[n]);
  ring_role_.resize(ring_offset_[n]);
  faces_made_.resize(n);
  vertices_made_.resize(n);
  cell_face_count_.resize(n);
#pragma omp parallel for schedule(guided)
  for (long i = 0; i < n; ++i) write_ring(static_cast<int>(i));
  // Prefix sums: the first face and vertex each particle numbers; the cells' face offsets.
  mesh_->cell_face_offset.resize(n + 1);
  int face_total = 0, vertex_total = 0, cell_face_total = 0;
  for (long i = 0; i < n; ++i) {
    const int faces = faces_made_[i], vertices = vertices_made_[i];
    faces_made_[i] = face_total;
    vertices_made_[i] = vertex_total;
    mesh_->cell_face_offset[i] = cell_face_total;
    face_total += faces;
    vertex_total += vertices;
    cell_face_total += cell_face_count_[i];
  }
  mesh_->cell_face_offset[n] = cell_face_total;
  vertex_triangle_.resize(vertex_total);
  vertex_of_root_.resize(tri_.size());
#pragma omp parallel for schedule(guided)
  for (long i = 0; i < n; ++i) {
    int id = vertices_made_[i];
    for (int s = ring_offset_[i]; s < ring_offset_[i + 1]; ++s) {
      if (!(ring_role_[s] & kOwnedVertex)) continue;
      const int root = root_[ring_triangle_[s]];
      vertex_of_root_[root] = id;
      vertex_triangle_[id++] = representative_[root];
    }
  }
  mesh_->face_left.resize(face_total);
  mesh_->face_right.resize(face_total);
  mesh_->face_vertex_a.resize(face_total);
  mesh_->face_vertex_b.resize(face_total);
  face_of_edge_.resize(3 * tri_.size());
#pragma omp parallel for schedule(guided)
  for (long i = 0; i < n; ++i) {
    int face = faces_made_[i];
    for (int s = ring_offset_[i]; s < ring_offset_[i + 1]; ++s) {
      if (!(ring_role_[s] & kOwnedFace)) continue;
      const int tri = ring_triangle_[s], k = ring_corner_[s];
      const int slot = 3 * tri + next_corner(k);
      const int next = tri_.neighbour[slot];
      mesh_->face_left[face] = static_cast<int>(i);
      mesh_->face_right[face] = tri_.corner[3 * tri + previous_corner(k)];
      mesh_->face_vertex_a[face] = vertex_of_root_[root_[tri]];
      mesh_->face_vertex_b[face] = vertex_of_root_[root_[next]];
      face_of_edge_[slot] = face;
      face_of_edge_[3 * next + edge_towards(next, tri)] = face;
      ++face;
    }
  }
  // Every cell's faces, its own and its lower neighbours'.
  mesh_->cell_faces.resize(cell_face_total);
#pragma omp parallel for schedule(guided)
  for (long i = 0; i < n; ++i) {
    int k = mesh_->cell_face_offset[i];
    for (int s = ring_offset_[i]; s < ring_offset_[i + 1]; ++s)
      if (ring_role_[s] & kFace)
        mesh_->cell_faces[k++] = face_of_edge_[3 * ring_triangle_[s] + next_corner(ring_corner_[s])];
  }
  mark_cells_touching_ghosts(*mesh_);
}

// Each Voronoi vertex: its triangle's circumcentre, snapped onto a wall it lies on, with its
// barycentric coordinates in the triangle for the motion between rebuilds.
void Builder::fill_vertices() {
  const auto n_vertices = static_cast<long>(vertex_triangle_.size());
  mesh_->vertex_x.resize(n_vertices);
  mesh_->vertex_y.resize(n_vertices);
  mesh_->vertex_constraint.resize(n_vertices);
  mesh_->vertex_point.resize(3 * n_vertices);
  mesh_->vertex_weight.resize(3 * n_vertices);
  mesh_->vertex_offset_x.assign(n_vertices, 0.0);
  mesh_->vertex_offset_y.assign(n_vertices, 0.0);
  mesh_->vertex_cluster.resize(n_vertices);
  const double snap = kWallSnapFraction * spacing_;
  const Domain& d = *domain_;
#pragma omp parallel for schedule(guided)
  for (long v = 0; v < n_vertices; ++v) {
    const int t = vertex_triangle_[v];
    double x = tri_.centre_x[t], y = tri_.centre_y[t];
    // A periodic seam is no side: its vertices move freely.
    const bool on_x = !d.periodic_x() && (std::abs(x - d.x_min) < snap || std::abs(x - d.x_max) < snap);
    const bool on_y = !d.periodic_y() && (std::abs(y - d.y_min) < snap || std::abs(y - d.y_max) < snap);
    if (on_x) x = std::abs(x - d.x_min) < snap ? d.x_min : d.x_max;
    if (on_y) y = std::abs(y - d.y_min) < snap ? d.y_min : d.y_max;
    mesh_->vertex_x[v] = x;
    mesh_->vertex_y[v] = y;
    mesh_->vertex_cluster[v] = static_cast<int>(v);
    mesh_->vertex_constraint[v] = on_x && on_y ? VertexConstraint::corner
                                  : on_x       ? VertexConstraint::on_x_wall
                                  : on_y       ? VertexConstraint::on_y_wall
                                               : VertexConstraint::free;
    const int* corner = &tri_.corner[3 * t];
    double w[3];
    barycentric(*points_, corner[0], corner[1], corner[2], tri_.centre_x[t], tri_.centre_y[t], w);
    for (int j = 0; j < 3; ++j) {
      mesh_->vertex_point[3 * v + j] = corner[j];
      mesh_->vertex_weight[3 * v + j] = w[j];
    }
  }
}

// Along a wall or outflow axis every real cell must close inside the box (then it is exactly
// the cell clipped to the box). Along a periodic axis cells cross the seam: each vertex's
// circumcircle must lie inside the band the ghosts cover, so no missing image could be
// nearer to it than its own triangle's points.
bool Builder::cells_inside_box(double band) const {
  const double tol = kWallSnapFraction * spacing_;
  const bool any_periodic = domain_->periodic_x() || domain_->periodic_y();
  const auto n_vertices = static_cast<long>(mesh_->n_vertices());
  bool all_inside = true;
#pragma omp parallel for schedule(static) reduction(&& : all_inside)
  for (long v = 0; v < n_vertices; ++v) {
    const double x = mesh_->vertex_x[v], y = mesh_->vertex_y[v];
    const int p = mesh_->vertex_point[3 * v];
    const double radius = any_periodic ? std::hypot(x - points_->x[p], y - points_->y[p]) : 0.0;
    const bool x_ok = domain_->periodic_x()
                          ? x - radius > domain_->x_min - band && x + radius < domain_->x_max + band
                          : x >= domain_->x_min - tol && x <= domain_->x_max + tol;
    const bool y_ok = domain_->periodic_y()
                          ? y - radius > domain_->y_min - band && y + radius < domain_->y_max + band
                          : y >= domain_->y_min - tol && y <= domain_->y_max + tol;
    all_inside = all_inside && x_ok && y_ok;
  }
  return all_inside;
}

}  // namespace

struct VoronoiMeshBuilder::Workspace {
  Builder builder;
  // The ghost band of the last build and its particle count: the next build starts there.
  double band = 0.0;
  std::size_t n_particles = 0;
};

VoronoiMeshBuilder::VoronoiMeshBuilder() : workspace_(std::make_unique<Workspace>()) {}
VoronoiMeshBuilder::~VoronoiMeshBuilder() = default;
VoronoiMeshBuilder::VoronoiMeshBuilder(VoronoiMeshBuilder&&) noexcept = default;
VoronoiMeshBuilder& VoronoiMeshBuilder::operator=(VoronoiMeshBuilder&&) noexcept = default;

void VoronoiMeshBuilder::build(const Particles& particles, const Domain& domain, Mesh& mesh,
                               PointPositions& points) {
  if (particles.size() == 0) throw PhysicsError("cannot build a mesh with no particles");
  check_inside(particles, domain);
  Builder& builder = workspace_->builder;
  builder.bind(particles, domain, mesh, points);
  const double spacing = std::sqrt(domain.area() / static_cast<double>(particles.size()));
  const double widest = std::max(domain.width(), domain.height());
  const double first_band = workspace_->n_particles == particles.size() && workspace_->band > 0.0
                                ? workspace_->band
                                : kInitialBandSpacings * spacing;
  for (double band = first_band;; band *= 2.0) {
    if (builder.attempt(band)) {
      workspace_->band = band;
      workspace_->n_particles = particles.size();
      return;
    }
    if (band > widest)
      throw PhysicsError("could not close the Voronoi cells inside the domain walls");
  }
}

bool VoronoiMeshBuilder::last_build_repaired() const {
  return workspace_->builder.last_kind() == TriangulationKind::repaired;
}

void build_voronoi_mesh(const Particles& particles, const Domain& domain, Mesh& mesh,
                        PointPositions& points) {
  VoronoiMeshBuilder().build(particles, domain, mesh, points);
}

}  // namespace tessera
