#include "tessera/solver/cell_coupling.hpp"

namespace tessera {

void CellCoupling::prepare(const Mesh& mesh, const PointPositions& points,
                           const Particles& particles, bool frictionless_interfaces,
                           bool void_gradients) {
  const auto n_faces = static_cast<long>(mesh.n_faces());
  face_kind.resize(n_faces);
  face_coupled.resize(n_faces);
#pragma omp parallel for schedule(guided)
  for (long f = 0; f < n_faces; ++f) {
    const int l = mesh.face_left[f];
    const int r = mesh.particle_of(mesh.face_right[f]);
    FaceKind kind = FaceKind::interior;
    if (mesh.is_boundary_face(f)) {
      kind = mesh.ghost_face_kind(f) == BoundaryKind::wall ? FaceKind::wall : FaceKind::outflow;
    } else if (particles.is_void[l] != particles.is_void[r]) {
      kind = FaceKind::free_surface;
    } else if (!particles.is_void[l] &&
               ((frictionless_interfaces && particles.material[l] != particles.material[r]) ||
                particles.failed[l] || particles.failed[r])) {
      // A spalled particle's faces carry compression only, as a frictionless interface.
      kind = FaceKind::slip_interface;
    }
    face_kind[f] = kind;
    // Gradients reach across welded faces and into the images beyond a wall or an outflow.
    face_coupled[f] = kind == FaceKind::interior || kind == FaceKind::wall || kind == FaceKind::outflow;
  }
  stencil.build(mesh, points, face_coupled);
  gradient.prepare(mesh, points, stencil,
                   void_gradients ? std::span<const std::uint8_t>() : std::span<const std::uint8_t>(particles.is_void));
}

}  // namespace tessera
