#pragma once
// Barth-Jespersen slope limiter on the Voronoi mesh (docs/method.md, "Reconstruction and
// limiting": our choice of the MUSCL limiter the paper leaves to Ball [2]): the factor psi in
// [0, 1] such that the reconstruction phi_c + psi grad phi . (x_mid - x_c) at every face
// midpoint stays within the range of phi over the cell and its coupled neighbours.
#include <vector>

#include "tessera/mesh/geometry.hpp"
#include "tessera/mesh/mesh.hpp"
#include "tessera/numerics/cell_stencil.hpp"

namespace tessera {

// psi for cell c. Face changes |delta| <= insignificant are round-off, not structure, and are
// not limited: otherwise a field that is zero up to round-off (the transverse velocity of a
// planar flow) gets a random factor, which the shared velocity factor would pass on to the
// other component.
// The range is over the cell and its coupled neighbours (stencil); every face counts.
double barth_jespersen_factor(const Mesh& mesh, const CellStencil& stencil,
                              const std::vector<double>& field, double grad_x, double grad_y,
                              int c, double insignificant);

// Whether the field whose unlimited gradients are (grad_x, grad_y) is smooth at cell c: the
// cell's gradient differs from each coupled neighbour's by at most half the larger of the two
// (images beyond the sides are not asked). A linear or gently curved field passes, and so does
// a ridge (a field that peaks across one direction while it varies along another, where
// Barth-Jespersen would cut it); a true extremum (the gradient vanishing), a jump (a shock, a
// contact) or noise does not.
bool gradient_is_smooth(const Mesh& mesh, const CellStencil& stencil,
                        const std::vector<double>& grad_x, const std::vector<double>& grad_y,
                        int c);

}  // namespace tessera
