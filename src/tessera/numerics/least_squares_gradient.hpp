#pragma once
// Cell gradients by least squares over the face neighbours, each squared error weighted by
// the shared face length S_k (paper eqs 32, 37-38; docs/method.md, "Reconstruction and limiting"):
//   M = sum_k S_k d_k d_k^T,  b = sum_k S_k (phi_k - phi_c) d_k,  grad phi_c = M^-1 b,
// with d_k = x_k - x_c. Exact for linear fields. Only faces marked coupled take part, so solid
// and void cells never see each other (section 3.5, criterion i).
#include <cstdint>
#include <vector>

#include "tessera/mesh/geometry.hpp"
#include "tessera/mesh/mesh.hpp"

namespace tessera {

class LeastSquaresGradient {
 public:
  // Factorises M for every cell; call once per step after the geometry changes.
  // face_coupled[f] != 0 when the two sides of face f see each other.
  void prepare(const Mesh& mesh, const PointPositions& points,
               const std::vector<std::uint8_t>& face_coupled);

  // Gradient of a field given at all points (cells then ghosts). A cell whose coupled
  // neighbours all lie on one line gets a zero gradient.
  void gradient(const Mesh& mesh, const PointPositions& points,
                const std::vector<std::uint8_t>& face_coupled, const std::vector<double>& field,
                std::vector<double>& grad_x, std::vector<double>& grad_y) const;

 private:
  std::vector<double> inverse_xx_, inverse_xy_, inverse_yy_;  // M^-1 per cell
};

}  // namespace tessera
