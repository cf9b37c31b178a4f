#pragma once
// Cell gradients by least squares over the face neighbours, each squared error weighted by
// the shared face length S_k (paper eqs 32, 37-38; docs/method.md, "Reconstruction and limiting"):
//   M = sum_k S_k d_k d_k^T,  b = sum_k S_k (phi_k - phi_c) d_k,  grad phi_c = M^-1 b,
// with d_k = x_k - x_c. Exact for linear fields. Only faces marked coupled take part, so solid
// and void cells never see each other (section 3.5, criterion i). prepare() stores, for each
// of a cell's faces, the weight vector S_k M^-1 d_k, so that each field's gradient is one pass
// over contiguous arrays: grad phi_c = sum_k (S_k M^-1 d_k)(phi_k - phi_c).
#include <cstdint>
#include <initializer_list>
#include <span>
#include <vector>

#include "tessera/mesh/geometry.hpp"
#include "tessera/mesh/mesh.hpp"
#include "tessera/numerics/cell_stencil.hpp"

namespace tessera {

// One field whose gradient is wanted, and where to put it.
struct FieldGradient {
  const std::vector<double>* field;  // at all points (cells then ghosts)
  std::vector<double>* grad_x;
  std::vector<double>* grad_y;
};

class LeastSquaresGradient {
 public:
  // Factorises M for every cell and stores the weights; call once per step after the
  // geometry changes. The stencil gives the coupled neighbours (CellStencil::build). With
  // `skip`, the cells marked in it (per cell, 1 = skip) have no gradient: it is zero, and not
  // worked out (cells whose gradients no operator reads).
  void prepare(const Mesh& mesh, const PointPositions& points, const CellStencil& stencil,
               std::span<const std::uint8_t> skip = {});

  // Gradient of a field given at all points (cells then ghosts). A cell whose coupled
  // neighbours lie (nearly) on one line gets the gradient along that line and none across it.
  void gradient(const Mesh& mesh, const CellStencil& stencil, const std::vector<double>& field,
                std::vector<double>& grad_x, std::vector<double>& grad_y) const {
    gradients(mesh, stencil, {{&field, &grad_x, &grad_y}});
  }
  // The gradients of several fields in one pass over the mesh (the weights read once), each
  // the same, bit for bit, as alone.
  void gradients(const Mesh& mesh, const CellStencil& stencil,
                 std::initializer_list<FieldGradient> fields) const;
  // Whether cell c was left out at prepare() (its gradients are zero).
  bool skipped(long c) const { return !skip_.empty() && skip_[static_cast<std::size_t>(c)] != 0; }

 private:
  // Per entry of mesh.cell_faces: S_k M^-1 d_k (zero when not coupled; M's pseudo-inverse
  // along its principal direction when the neighbours lie nearly on one line).
  std::vector<double> weight_x_, weight_y_;
  std::vector<std::uint8_t> skip_;  // per cell: no gradient (empty: every cell has one)
};

}  // namespace tessera
