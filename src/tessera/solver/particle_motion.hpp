#pragma once
// How the particles (the mesh generators) move (docs/method.md, "Particle motion").
#include <vector>

#include "tessera/core/domain.hpp"
#include "tessera/mesh/geometry.hpp"
#include "tessera/mesh/mesh.hpp"

namespace tessera {

// The velocity at level n with which each particle enters eq. (45): its cell's own velocity
// (u, v), except normal to a reflective wall or inflow aperture that the cell touches, or to a
// reflective side of the domain its generator lies within three cell sizes of, where it is the
// velocity of the cell's centroid implied by the normal velocities of its faces when the flow
// strikes the wall or leaves it, and where the flow runs along the wall, whichever of the two
// carries the generator less toward the wall (blended by the share of the speed normal to the
// wall). A
// face of length S_k moving along its outward normal at w_k sweeps area w_k S_k about its
// midpoint x_k, so d(V x_c)/dt = sum_k w_k S_k x_k and, with dV/dt = sum_k w_k S_k,
//   dx_c/dt = (1/V) sum_k w_k S_k (x_k - x_c),
// which is exactly U for any uniform velocity U (sum_k S_k (x_k - x_c) n_k^T = V I on a closed
// polygon). face_velocity_left/right: each side's view of the face's normal velocity u*.
void generator_velocity(const Mesh& mesh, const PointPositions& points,
                        const std::vector<double>& face_velocity_left,
                        const std::vector<double>& face_velocity_right,
                        const std::vector<double>& cell_u, const std::vector<double>& cell_v,
                        const Domain& domain, std::vector<double>& velocity_x,
                        std::vector<double>& velocity_y);

}  // namespace tessera
