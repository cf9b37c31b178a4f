#pragma once
// Dukowicz's two-shock Riemann solver (Dukowicz, J. Comput. Phys. 61, 1985; docs/method.md,
// "Riemann solver"):
// each side's wave is one quadratic in the contact velocity, reflected at its extremum so
// that it stays monotone, and the contact state is the intersection of the two curves,
// found in closed form (no iteration). p* is not clamped at a tension limit: the caller
// clamps it, with one value for both sides, so that fluxes stay conservative.
#include "tessera/riemann/riemann_solver.hpp"

namespace tessera {

class DukowiczSolver final : public RiemannSolver {
 public:
  std::string name() const override { return "dukowicz"; }
  RiemannSolution solve(const RiemannSide& left, const RiemannSide& right) const override;
};

}  // namespace tessera
