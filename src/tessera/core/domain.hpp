#pragma once
// The rectangular computational domain. Its four sides are reflective walls, made by mirror
// ghost particles (docs/method.md, "Walls").

namespace tessera {

struct Domain {
  double x_min = 0.0, x_max = 1.0, y_min = 0.0, y_max = 1.0;

  double width() const { return x_max - x_min; }
  double height() const { return y_max - y_min; }
  double area() const { return width() * height(); }
  bool contains(double x, double y) const {
    return x > x_min && x < x_max && y > y_min && y < y_max;
  }
};

}  // namespace tessera
