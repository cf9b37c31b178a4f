#pragma once
// The rectangular computational domain and what each of its four sides is (docs/method.md,
// "Boundaries"): a reflective wall (mirror ghosts, the default), an outflow (transmissive:
// mirror ghosts carrying the cell's own state, and particles that reach the side leave the
// run) or periodic (both sides of an axis together: translated ghosts, and particles that
// cross one side come back through the other).
#include <array>
#include <cmath>

namespace tessera {

enum class Side { x_min = 0, x_max = 1, y_min = 2, y_max = 3 };
enum class BoundaryKind { wall, outflow, periodic };

inline constexpr std::array<Side, 4> kSides = {Side::x_min, Side::x_max, Side::y_min, Side::y_max};
inline constexpr const char* side_name(Side s) {
  switch (s) {
    case Side::x_min: return "x_min";
    case Side::x_max: return "x_max";
    case Side::y_min: return "y_min";
    case Side::y_max: return "y_max";
  }
  return "";
}

// A side of the box and a point's distance to it (negative outside the box).
struct NearestSide {
  Side side = Side::x_min;
  double distance = INFINITY;
};

struct Domain {
  double x_min = 0.0, x_max = 1.0, y_min = 0.0, y_max = 1.0;
  // Indexed by Side.
  std::array<BoundaryKind, 4> boundary = {BoundaryKind::wall, BoundaryKind::wall,
                                          BoundaryKind::wall, BoundaryKind::wall};

  double width() const { return x_max - x_min; }
  double height() const { return y_max - y_min; }
  double area() const { return width() * height(); }
  BoundaryKind kind(Side s) const { return boundary[static_cast<int>(s)]; }
  bool periodic_x() const { return kind(Side::x_min) == BoundaryKind::periodic; }
  bool periodic_y() const { return kind(Side::y_min) == BoundaryKind::periodic; }
  bool contains(double x, double y) const {
    return x > x_min && x < x_max && y > y_min && y < y_max;
  }
  // The side nearest to (x, y) that is not periodic, and the distance to it.
  NearestSide nearest_side(double x, double y) const {
    NearestSide nearest;
    for (const Side side : kSides) {
      if (kind(side) == BoundaryKind::periodic) continue;
      const double distance = side == Side::x_min   ? x - x_min
                              : side == Side::x_max ? x_max - x
                              : side == Side::y_min ? y - y_min
                                                    : y_max - y;
      if (distance < nearest.distance) nearest = {side, distance};
    }
    return nearest;
  }
  // The image of (x, y) in the box along the periodic axes: x in [x_min, x_max) when x is
  // periodic, and likewise y; a non-periodic coordinate is returned as it is.
  void wrap(double& x, double& y) const {
    if (periodic_x()) x = wrap_into(x, x_min, width());
    if (periodic_y()) y = wrap_into(y, y_min, height());
  }

 private:
  static double wrap_into(double a, double low, double length) {
    if (a >= low && a < low + length) return a;
    const double wrapped = a - length * std::floor((a - low) / length);
    return wrapped < low + length ? wrapped : low;  // round-off at the upper end
  }
};

}  // namespace tessera
