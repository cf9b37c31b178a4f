#pragma once
// A square lattice of nx x ny particles filling the box, each moved by up to `jitter` of the
// spacing in x and y (seeded), for the mesh tests.
#include <random>

#include "tessera/core/domain.hpp"
#include "tessera/core/particles.hpp"

namespace tessera::testing_mesh {

inline Particles jittered_lattice(const Domain& d, int nx, int ny, double jitter, unsigned seed) {
  Particles p;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> shake(-jitter, jitter);
  const double hx = d.width() / nx, hy = d.height() / ny;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      p.add(d.x_min + (i + 0.5 + shake(rng)) * hx, d.y_min + (j + 0.5 + shake(rng)) * hy, 0, 0,
            1, 1, 1, 0, false);
  return p;
}

}  // namespace tessera::testing_mesh
