#pragma once
// Inflow apertures (paper section 4.4): new particles enter through a segment of a wall, a
// layer at a time, so that the Voronoi mesh behind the inflowing material never opens a gap.
//
// The front of an aperture is the particle nearest its wall among those whose coordinate
// along the wall lies on the segment (the box depth when there is none). Whenever the front
// lies at least one and a half spacings in from the wall, a new layer is laid one spacing
// behind it, so its depth is between half a spacing and half a spacing plus one step's
// travel, and the layers keep their spacing exactly: the mass admitted per unit time is
// density x speed x segment length. The deck's regions are the initial condition; an
// aperture facing empty space fills it with layers at t = 0.
//
// A layer has n = round(segment length / spacing) particles (at least one), spaced
// segment length / n along the segment; each gets the mass density x spacing x (length / n),
// its lattice cell, and velocity `speed` along the inward normal. The wall face of a cell on
// the segment is a piston moving inward at `speed` (wall_face_velocity), so the inflowing
// material moves in at that speed whatever lies ahead of it.
#include <cstddef>
#include <vector>

#include "tessera/core/domain.hpp"
#include "tessera/core/particles.hpp"
#include "tessera/material/material.hpp"
#include "tessera/mesh/mesh.hpp"
#include "tessera/solver/boundary_flow.hpp"
#include "tessera/solver/inflow_spec.hpp"

namespace tessera {

class InflowAperture {
 public:
  InflowAperture(std::vector<InflowSpec> specs, const Domain& domain);

  // Appends the layers due (pressure and sound speed from the EOS); returns how many
  // particles were added. The caller must rebuild the mesh when any were. With a flow, what
  // they bring in is counted against their wall (the layers of t = 0 are initial state).
  std::size_t add_layers(Particles& particles, const MaterialTable& materials,
                         BoundaryFlow* flow = nullptr) const;

 private:
  std::vector<InflowSpec> specs_;
  Domain domain_;
};

// The velocity of wall face f along its normal (out of the cell, into the wall): -speed when
// the face's midpoint lies on an aperture's segment, 0 on a reflective wall.
double wall_face_velocity(const std::vector<InflowSpec>& specs, const Mesh& mesh, std::size_t f);

}  // namespace tessera
