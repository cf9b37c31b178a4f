#include "tessera/io/contour_lines.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

namespace tessera {

namespace {

struct Node {
  double x, y, value;
};

// The area centroid of cell c's polygon.
Node centroid(const CellPolygons& cells, std::size_t c, double value) {
  double area2 = 0.0, cx = 0.0, cy = 0.0;
  const int begin = cells.offset[c], end = cells.offset[c + 1];
  for (int k = begin; k < end; ++k) {
    const int a = cells.vertex[k], b = cells.vertex[k + 1 < end ? k + 1 : begin];
    const double cross = cells.vertex_x[a] * cells.vertex_y[b] - cells.vertex_x[b] * cells.vertex_y[a];
    area2 += cross;
    cx += (cells.vertex_x[a] + cells.vertex_x[b]) * cross;
    cy += (cells.vertex_y[a] + cells.vertex_y[b]) * cross;
  }
  return {cx / (3.0 * area2), cy / (3.0 * area2), value};
}

// Vertex -> the cells around it, compressed rows.
struct CellsAroundVertices {
  std::vector<int> offset, cell;
};

CellsAroundVertices cells_around_vertices(const CellPolygons& cells) {
  CellsAroundVertices around;
  around.offset.assign(cells.vertex_x.size() + 1, 0);
  for (int v : cells.vertex) ++around.offset[v + 1];
  for (std::size_t v = 0; v < cells.vertex_x.size(); ++v) around.offset[v + 1] += around.offset[v];
  around.cell.resize(cells.vertex.size());
  std::vector<int> filled(around.offset.begin(), around.offset.end() - 1);
  for (std::size_t c = 0; c < cells.n_cells(); ++c)
    for (int k = cells.offset[c]; k < cells.offset[c + 1]; ++k)
      around.cell[filled[cells.vertex[k]]++] = static_cast<int>(c);
  return around;
}

// The segment of `level` across one triangle: a node counts as above when value >= level, and
// the line crosses the two edges whose ends differ.
void march_triangle(const std::array<Node, 3>& t, double level, std::vector<Segment>& out) {
  std::array<double, 4> crossing{};
  int found = 0;
  for (int e = 0; e < 3; ++e) {
    const Node& a = t[e];
    const Node& b = t[(e + 1) % 3];
    if ((a.value >= level) == (b.value >= level)) continue;
    const double w = (level - a.value) / (b.value - a.value);
    crossing[2 * found] = a.x + w * (b.x - a.x);
    crossing[2 * found + 1] = a.y + w * (b.y - a.y);
    ++found;
  }
  if (found == 2) out.push_back({crossing[0], crossing[1], crossing[2], crossing[3]});
}

void contour_triangle(const std::array<Node, 3>& t, double interval, std::vector<Segment>& out) {
  const auto [lo, hi] = std::minmax({t[0].value, t[1].value, t[2].value});
  for (double k = std::ceil(lo / interval); k * interval <= hi; ++k)
    march_triangle(t, k * interval, out);
}

}  // namespace

std::vector<Segment> contour_segments(const CellPolygons& cells, std::span<const double> values,
                                      double interval, int max_levels) {
  assert(values.size() == cells.n_cells());
  assert(interval > 0.0);
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (double value : values)
    if (std::isfinite(value)) lo = std::min(lo, value), hi = std::max(hi, value);
  if (lo <= hi && (hi - lo) / interval > max_levels)
    throw std::runtime_error(fmt::format(
        "a contour interval of {:g} draws more than {} levels between {:g} and {:g}", interval,
        max_levels, lo, hi));

  // A value within round-off of a level (1e-9 of the field's largest magnitude) is on it: a
  // region at rest, whose stress is 1e-13 Pa of noise about zero, draws no line of its own
  // (it drew a thicket of zigzags through the undisturbed target of the low-velocity impact).
  const double round_off = 1e-9 * std::max(std::abs(lo), std::abs(hi));
  const auto on_level = [&](double value) {
    if (!std::isfinite(value)) return value;
    const double level = interval * std::round(value / interval);
    return std::abs(value - level) <= round_off ? level : value;
  };
  std::vector<Node> nodes;
  for (std::size_t c = 0; c < cells.n_cells(); ++c)
    nodes.push_back(centroid(cells, c, on_level(values[c])));
  const CellsAroundVertices around = cells_around_vertices(cells);
  std::vector<Segment> segments;
  std::vector<int> ring;
  for (std::size_t v = 0; v < cells.vertex_x.size(); ++v) {
    ring.assign(around.cell.begin() + around.offset[v], around.cell.begin() + around.offset[v + 1]);
    const bool all_finite = std::all_of(ring.begin(), ring.end(), [&](int c) {
      return std::isfinite(nodes[c].value);
    });
    if (ring.size() < 3 || !all_finite) continue;
    const auto angle = [&](int c) {
      return std::atan2(nodes[c].y - cells.vertex_y[v], nodes[c].x - cells.vertex_x[v]);
    };
    std::sort(ring.begin(), ring.end(), [&](int a, int b) { return angle(a) < angle(b); });
    for (std::size_t k = 1; k + 1 < ring.size(); ++k)
      contour_triangle({nodes[ring[0]], nodes[ring[k]], nodes[ring[k + 1]]}, interval, segments);
  }
  return segments;
}

}  // namespace tessera
