#include "tessera/mesh/voronoi_builder.hpp"

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <cmath>
#include <numeric>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "tessera/core/error.hpp"
#include "tessera/mesh/geometry.hpp"

namespace tessera {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using VertexBase = CGAL::Triangulation_vertex_base_with_info_2<int, Kernel>;  // point index
using FaceBase = CGAL::Triangulation_face_base_with_info_2<int, Kernel>;      // triangle index
using Delaunay = CGAL::Delaunay_triangulation_2<
    Kernel, CGAL::Triangulation_data_structure_2<VertexBase, FaceBase>>;
using Point = Kernel::Point_2;

// A Voronoi edge shorter than this fraction of its Delaunay edge is a co-circular artefact.
constexpr double kDegenerateEdgeFraction = 1e-9;
// A vertex closer to a wall than this fraction of the spacing is on the wall.
constexpr double kWallSnapFraction = 1e-9;
// First ghost band, in particle spacings; doubled until every real cell closes in the box.
constexpr double kInitialBandSpacings = 3.0;

struct UnionFind {
  std::vector<int> parent;
  void reset(int n) {
    parent.resize(n);
    std::iota(parent.begin(), parent.end(), 0);
  }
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
// (docs/method.md, "Boundaries").
void make_ghosts(const Particles& p, const Domain& d, double band, Mesh& mesh) {
  clear_ghosts(mesh);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const bool near_x[2] = {p.x[i] - d.x_min < band, d.x_max - p.x[i] < band};
    const bool near_y[2] = {p.y[i] - d.y_min < band, d.y_max - p.y[i] < band};
    const AxisImage x_images[2] = {image_across(d, Side::x_min, d.x_min, d.width(), true),
                                   image_across(d, Side::x_max, d.x_max, d.width(), false)};
    const AxisImage y_images[2] = {image_across(d, Side::y_min, d.y_min, d.height(), true),
                                   image_across(d, Side::y_max, d.y_max, d.height(), false)};
    const int s = static_cast<int>(i);
    // (This order of the images keeps the triangulation of co-circular lattices as it was.)
    for (int a = 0; a < 2; ++a) {
      if (near_x[a]) add_ghost(mesh, s, &x_images[a], nullptr);
      if (near_y[a]) add_ghost(mesh, s, nullptr, &y_images[a]);
      for (int b = 0; b < 2; ++b)
        if (near_x[a] && near_y[b]) add_ghost(mesh, s, &x_images[a], &y_images[b]);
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

void check_inside(const Particles& p, const Domain& d) {
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!inside(d, p.x[i], p.y[i]))
      throw PhysicsError(fmt::format(
          "{} {} (material index {}) at ({:.6g}, {:.6g}) m, moving at ({:.6g}, {:.6g}) m/s, "
          "is outside the domain [{:.6g}, {:.6g}] x [{:.6g}, {:.6g}] m (or on a wall): it "
          "crossed a wall in one step; lower run.cfl or rebuild the mesh more often "
          "(run.mesh_rebuild_every)",
          p.is_void[i] ? "void particle" : "particle", i, p.material[i], p.x[i], p.y[i], p.u[i],
          p.v[i], d.x_min, d.x_max, d.y_min, d.y_max));
  }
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

 private:
  bool triangulate();
  void merge_degenerate_vertices();
  void clear_vertices();
  int vertex_of(int triangle);
  void make_faces();
  bool cells_inside_box(double band) const;

  // The problem being meshed, bound for one build.
  const Particles* particles_ = nullptr;
  const Domain* domain_ = nullptr;
  Mesh* mesh_ = nullptr;
  PointPositions* points_ = nullptr;
  Delaunay dt_;
  std::vector<std::pair<Point, int>> input_;
  std::vector<Delaunay::Vertex_handle> handle_;  // per point
  std::vector<Delaunay::Face_handle> triangles_;
  std::vector<double> centre_x_, centre_y_;      // circumcentre per triangle
  UnionFind merged_;
  std::vector<int> vertex_of_triangle_;
  std::vector<int> face_of_edge_;  // 3 per triangle: mesh face across edge i, or -1
  double spacing_ = 0.0;
};

bool Builder::attempt(double band) {
  const auto n = particles_->size();
  mesh_->n_cells = n;
  make_ghosts(*particles_, *domain_, band, *mesh_);
  update_point_positions(*particles_, *mesh_, *points_);
  spacing_ = std::sqrt(domain_->area() / static_cast<double>(n));
  if (!triangulate()) return false;
  merge_degenerate_vertices();
  clear_vertices();
  make_faces();
  if (!compute_face_and_cell_geometry(*points_, *mesh_)) {
    // Name the first cell that came out inverted: its particle and where.
    std::string where;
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

bool Builder::triangulate() {
  const auto n_points = mesh_->n_points();
  input_.resize(n_points);
  for (std::size_t i = 0; i < n_points; ++i)
    input_[i] = {Point(points_->x[i], points_->y[i]), static_cast<int>(i)};
  dt_.clear();
  dt_.insert(input_.begin(), input_.end());
  if (dt_.number_of_vertices() != n_points)
    throw PhysicsError("two particles occupy the same position; the Voronoi mesh is undefined");
  handle_.assign(n_points, Delaunay::Vertex_handle());
  for (auto v = dt_.finite_vertices_begin(); v != dt_.finite_vertices_end(); ++v)
    handle_[v->info()] = v;
  triangles_.clear();
  centre_x_.clear();
  centre_y_.clear();
  for (auto f = dt_.finite_faces_begin(); f != dt_.finite_faces_end(); ++f) {
    f->info() = static_cast<int>(triangles_.size());
    triangles_.push_back(f);
    const Point c = dt_.circumcenter(f);
    centre_x_.push_back(c.x());
    centre_y_.push_back(c.y());
  }
  // Every real point must be surrounded by finite triangles: none may lie on the convex hull.
  auto hull = dt_.incident_vertices(dt_.infinite_vertex()), done = hull;
  do {
    if (static_cast<std::size_t>(hull->info()) < mesh_->n_cells) return false;
  } while (++hull != done);
  return true;
}

// Co-circular points (square lattices) give triangles with one circumcentre: merge them into
// one Voronoi vertex so no zero-length face is made.
void Builder::merge_degenerate_vertices() {
  merged_.reset(static_cast<int>(triangles_.size()));
  for (auto e = dt_.finite_edges_begin(); e != dt_.finite_edges_end(); ++e) {
    const auto f = e->first;
    const int i = e->second;
    const auto g = f->neighbor(i);
    if (dt_.is_infinite(f) || dt_.is_infinite(g)) continue;
    const auto va = f->vertex(Delaunay::cw(i)), vb = f->vertex(Delaunay::ccw(i));
    if (static_cast<std::size_t>(va->info()) >= mesh_->n_cells &&
        static_cast<std::size_t>(vb->info()) >= mesh_->n_cells)
      continue;  // between two ghosts: no face of a real cell
    const double ex = va->point().x() - vb->point().x(), ey = va->point().y() - vb->point().y();
    const double dx = centre_x_[f->info()] - centre_x_[g->info()];
    const double dy = centre_y_[f->info()] - centre_y_[g->info()];
    if (dx * dx + dy * dy < kDegenerateEdgeFraction * kDegenerateEdgeFraction * (ex * ex + ey * ey))
      merged_.unite(f->info(), g->info());
  }
}

void Builder::clear_vertices() {
  mesh_->vertex_x.clear();
  mesh_->vertex_y.clear();
  mesh_->vertex_point.clear();
  mesh_->vertex_weight.clear();
  mesh_->vertex_constraint.clear();
  vertex_of_triangle_.assign(triangles_.size(), -1);
}

// The Voronoi vertex of a (merged) triangle, made on first use: its circumcentre, snapped onto
// a wall it lies on, with its barycentric coordinates in the triangle for later motion.
int Builder::vertex_of(int triangle) {
  const int root = merged_.find(triangle);
  if (vertex_of_triangle_[root] >= 0) return vertex_of_triangle_[root];
  const int id = static_cast<int>(mesh_->vertex_x.size());
  vertex_of_triangle_[root] = id;
  const double snap = kWallSnapFraction * spacing_;
  double x = centre_x_[root], y = centre_y_[root];
  // A periodic seam is no side: its vertices move freely.
  const bool on_x = !domain_->periodic_x() &&
                    (std::abs(x - domain_->x_min) < snap || std::abs(x - domain_->x_max) < snap);
  const bool on_y = !domain_->periodic_y() &&
                    (std::abs(y - domain_->y_min) < snap || std::abs(y - domain_->y_max) < snap);
  if (on_x) x = std::abs(x - domain_->x_min) < snap ? domain_->x_min : domain_->x_max;
  if (on_y) y = std::abs(y - domain_->y_min) < snap ? domain_->y_min : domain_->y_max;
  mesh_->vertex_x.push_back(x);
  mesh_->vertex_y.push_back(y);
  mesh_->vertex_constraint.push_back(on_x && on_y ? VertexConstraint::corner
                                    : on_x       ? VertexConstraint::on_x_wall
                                    : on_y       ? VertexConstraint::on_y_wall
                                                 : VertexConstraint::free);
  const auto t = triangles_[root];
  int corner[3];
  for (int j = 0; j < 3; ++j) corner[j] = t->vertex(j)->info();
  double w[3];
  barycentric(*points_, corner[0], corner[1], corner[2], centre_x_[root], centre_y_[root], w);
  for (int j = 0; j < 3; ++j) {
    mesh_->vertex_point.push_back(corner[j]);
    mesh_->vertex_weight.push_back(w[j]);
  }
  return id;
}

// Walks each real point's triangles counter-clockwise; consecutive triangles f_k, f_k+1 share
// the Delaunay edge (v, w) whose dual Voronoi edge runs from vertex(f_k) to vertex(f_k+1).
void Builder::make_faces() {
  mesh_->face_left.clear();
  mesh_->face_right.clear();
  mesh_->face_vertex_a.clear();
  mesh_->face_vertex_b.clear();
  mesh_->cell_faces.clear();
  mesh_->cell_face_offset.assign(1, 0);
  face_of_edge_.assign(3 * triangles_.size(), -1);
  for (std::size_t i = 0; i < mesh_->n_cells; ++i) {
    const auto v = handle_[i];
    auto fc = dt_.incident_faces(v), done = fc;
    do {
      const auto f = Delaunay::Face_handle(fc);
      const auto next = f->neighbor(Delaunay::ccw(f->index(v)));
      const int a = vertex_of(f->info());
      const int b = vertex_of(next->info());
      if (a == b) continue;  // degenerate edge, merged away
      const int slot = 3 * f->info() + Delaunay::ccw(f->index(v));
      int face = face_of_edge_[slot];
      if (face < 0) {
        const int w = f->vertex(Delaunay::cw(f->index(v)))->info();
        face = static_cast<int>(mesh_->face_left.size());
        mesh_->face_left.push_back(static_cast<int>(i));
        mesh_->face_right.push_back(w);
        mesh_->face_vertex_a.push_back(a);
        mesh_->face_vertex_b.push_back(b);
        face_of_edge_[slot] = face;
        face_of_edge_[3 * next->info() + next->index(f)] = face;
      }
      mesh_->cell_faces.push_back(face);
    } while (++fc != done);
    mesh_->cell_face_offset.push_back(static_cast<int>(mesh_->cell_faces.size()));
  }
}

// Along a wall or outflow axis every real cell must close inside the box (then it is exactly
// the cell clipped to the box). Along a periodic axis cells cross the seam: each vertex's
// circumcircle must lie inside the band the ghosts cover, so no missing image could be
// nearer to it than its own triangle's points.
bool Builder::cells_inside_box(double band) const {
  const double tol = kWallSnapFraction * spacing_;
  const bool any_periodic = domain_->periodic_x() || domain_->periodic_y();
  for (std::size_t v = 0; v < mesh_->n_vertices(); ++v) {
    const double x = mesh_->vertex_x[v], y = mesh_->vertex_y[v];
    const int p = mesh_->vertex_point[3 * v];
    const double radius = any_periodic ? std::hypot(x - points_->x[p], y - points_->y[p]) : 0.0;
    const bool x_ok = domain_->periodic_x()
                          ? x - radius > domain_->x_min - band && x + radius < domain_->x_max + band
                          : x >= domain_->x_min - tol && x <= domain_->x_max + tol;
    const bool y_ok = domain_->periodic_y()
                          ? y - radius > domain_->y_min - band && y + radius < domain_->y_max + band
                          : y >= domain_->y_min - tol && y <= domain_->y_max + tol;
    if (!x_ok || !y_ok) return false;
  }
  return true;
}

}  // namespace

struct VoronoiMeshBuilder::Workspace {
  Builder builder;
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
  for (double band = kInitialBandSpacings * spacing;; band *= 2.0) {
    if (builder.attempt(band)) return;
    if (band > widest)
      throw PhysicsError("could not close the Voronoi cells inside the domain walls");
  }
}

void build_voronoi_mesh(const Particles& particles, const Domain& domain, Mesh& mesh,
                        PointPositions& points) {
  VoronoiMeshBuilder().build(particles, domain, mesh, points);
}

}  // namespace tessera
