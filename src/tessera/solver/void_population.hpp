#pragma once
// How many void particles there are, and where (docs/method.md, "Void particles"). Void
// particles only keep the mesh whole around free surfaces (section 3.5), so their number is
// ours to choose. At each rebuild, on the fresh mesh:
//  - a void cell smaller than remove_fraction of its reference area is removed: void squeezed
//    out between approaching surfaces, void crushed against a wall (also: a void particle
//    closer to a wall than remove_fraction of its cell's size). The space goes to its
//    neighbours; two surfaces that meet become an interface;
//  - a void cell smaller than its reference is removed once the material has closed on it:
//    when its material neighbours converge on it and their own volumes m / rho exceed their
//    cells by at least the part of its area they would get (their share of its perimeter), so
//    that removing it lowers their volumetric error: a bubble the material fills, void in a
//    closing corner;
//  - a void cell larger than split_ratio times its reference area is split in two (the new
//    particle, a copy of the old, halfway from it toward its cell's farthest vertex), so free
//    surfaces keep their resolution as void opens behind them.
//  - a material cell at a free surface larger than (1 + fill_above) m / rho gets a new void
//    particle on the join to its void neighbour across its longest face with void, placed so
//    that the face to it cuts the cell's excess away (never nearer than half the cell's size
//    sqrt(m / rho), nor nearer that neighbour than it): one void particle that serves cells too
//    large and too small at once cannot pull both right (solver/void_motion.hpp);
//  - two material cells, one of them failed (spall), that are parting get a void particle
//    between them once their gap would be better filled by void than shared (open_cracks), so
//    void moves into an opening crack; a problem without void particles has none to copy.
// The reference area of a void cell that touches material is the mean area of its material
// neighbours (the local resolution of the surface); of any other void cell, its own
// thermodynamic volume m / rho (its initial area for the kinematic void; a split copies it, so
// splitting a cell halves its area and not its reference: splits converge).
// Material particles are never removed or added and keep their order; removed void particles
// close up the arrays, new ones are appended.
#include <cstdint>
#include <vector>

#include "tessera/core/particles.hpp"
#include "tessera/mesh/coordinates.hpp"
#include "tessera/mesh/geometry.hpp"
#include "tessera/mesh/mesh.hpp"
#include "tessera/solver/run_control.hpp"

namespace tessera {

struct VoidPopulationChange {
  long removed = 0, added = 0;
  bool any() const { return removed > 0 || added > 0; }
};

class VoidPopulation {
 public:
  VoidPopulationChange adjust(const Mesh& mesh, const PointPositions& points,
                              const Coordinates& coordinates, const VoidControl& control,
                              Particles& particles);
  // Whether some void cell of the (convected) mesh is already below kForcedRemovalShare of the
  // removal threshold: then the mesh is rebuilt now, before the closing surfaces overrun the
  // squeezed particle. Cells between the two thresholds wait for the next scheduled rebuild,
  // so that a surface sweeping through void does not force a rebuild at every step.
  static constexpr double kForcedRemovalShare = 0.5;
  bool removal_due(const Mesh& mesh, const PointPositions& points, const Coordinates& coordinates,
                   const VoidControl& control, const Particles& particles) const;

 private:
  long open_cracks(const Mesh& mesh, const Coordinates& coordinates, Particles& particles);
  long fill_surfaces(const Mesh& mesh, const PointPositions& points, const Coordinates& coordinates,
                     double fill_above, Particles& particles);

  std::vector<std::uint8_t> remove_;
  std::vector<int> fastest_opening_;  // per failed cell: the face it separates fastest across
  std::vector<int> split_toward_vertex_;  // per cell: the vertex a split aims at, or -1
  std::vector<int> fill_toward_;          // per material cell: its face toward the void to fill, or -1
  std::vector<std::uint8_t> void_taken_;  // per cell: a void particle already filled toward
};

}  // namespace tessera
