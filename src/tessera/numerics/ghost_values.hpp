#pragma once
// Cell-centred values extended to the ghosts through the mesh's ghost map (docs/method.md,
// "Boundaries"): scalars are copied from the source particle; across a wall the velocity
// component normal to it changes sign (R u, and R s R for the deviatoric stress); outflow and
// periodic images carry the source's values unchanged.
#include <vector>

#include "tessera/mesh/mesh.hpp"

namespace tessera {

// even: a scalar or s_xx, s_yy; odd_in_x: u; odd_in_y: v; odd_in_each: s_xy, which changes
// sign once per mirror.
enum class MirrorParity { even, odd_in_x, odd_in_y, odd_in_each };

// out[0..n_cells) = values, out[n_cells + g] = the ghost's image of its source's value.
void extend_to_ghosts(const Mesh& mesh, const std::vector<double>& values, MirrorParity parity,
                      std::vector<double>& out);

// The same in place: field holds the cell values on entry, all points' values on exit.
void extend_to_ghosts_in_place(const Mesh& mesh, MirrorParity parity, std::vector<double>& field);

}  // namespace tessera
