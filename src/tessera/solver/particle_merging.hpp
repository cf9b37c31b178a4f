#pragma once
// Material particles crowded together are merged into one (docs/method.md, "Crowded material
// particles merge"; beyond the paper). Where a violent flow squeezes the particles of one
// material against each other (the ejecta lips of the high-velocity impacts, section 4.4), two
// generators a small fraction of a cell apart cut thin cells between them: their power weights
// (solver/volume_matching.hpp) are capped by the face margins there, so the cells cannot hold
// m / rho, and the thinnest of them set the timestep. Two such particles become one, with
//  - mass, momentum, volume m / rho and the centre of mass kept exactly;
//  - total energy kept exactly: the kinetic energy of their relative motion, which the merge
//    removes, goes into the internal energy;
//  - the deviatoric stress the volume-weighted mean of the two (inside the yield surface when
//    both are: von Mises' surface is convex), the plastic strain the mass-weighted mean;
//  - pressure and sound speed from the material's EOS at the merged density and energy.
// Only particles of the same material that touch (share a face not across a periodic seam),
// neither void nor failed (spall), each merged at most once per rebuild. The survivor is the
// lower index and keeps its id; the other leaves the arrays, which close up in order.
#include <cstdint>
#include <vector>

#include "tessera/core/particles.hpp"
#include "tessera/material/material.hpp"
#include "tessera/mesh/coordinates.hpp"
#include "tessera/mesh/geometry.hpp"
#include "tessera/mesh/mesh.hpp"

namespace tessera {

class ParticleMerging {
 public:
  // On the mesh just built: every pair of touching particles of one material whose distance is
  // below closer_than x the size of the smaller of the two, the square root of its
  // thermodynamic volume's in-plane area, is merged (the nearest such
  // neighbour of each; a particle already merged into another waits for the next rebuild).
  // Returns how many particles were merged away (the mesh must then be built again).
  long merge_crowded(const Mesh& mesh, const PointPositions& points,
                     const Coordinates& coordinates, const MaterialTable& materials,
                     double closer_than, Particles& particles);

 private:
  std::vector<int> partner_;            // per cell: its nearest crowded neighbour, or -1
  std::vector<std::uint8_t> touched_;   // per cell: merged this rebuild (either side)
  std::vector<std::uint8_t> leaves_;    // per particle: merged into another, leaves the arrays
};

}  // namespace tessera
