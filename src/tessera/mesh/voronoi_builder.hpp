#pragma once
// Builds the Voronoi mesh of the particles inside the box (paper section 3.1; docs/method.md,
// "Boundaries" and "Degenerate lattices").
#include <memory>

#include "tessera/core/domain.hpp"
#include "tessera/mesh/delaunay_triangulation.hpp"
#include "tessera/core/particles.hpp"
#include "tessera/mesh/geometry.hpp"
#include "tessera/mesh/mesh.hpp"

namespace tessera {

// Rebuilds `mesh` from the particle positions: the ghost map (mirror images across walls and
// outflows, translations across periodic pairs, in a band wide enough that every real cell is
// closed), the Delaunay triangulation with
// exact predicates, its dual Voronoi cells, faces and vertices. Faces shorter than a tiny
// fraction of the particle spacing (co-circular lattices) are dropped and their two vertices
// merged, so a square lattice gives square cells. Reuses mesh's storage (no allocation once
// the arrays have grown to size). Throws PhysicsError when a particle has left the box (along
// a periodic axis the caller wraps the positions into [low, high) first: Domain::wrap).
// Also fills the positions of all points, particles then ghosts.
void build_voronoi_mesh(const Particles& particles, const Domain& domain, Mesh& mesh,
                        PointPositions& points);

// The same, keeping the triangulation and the builder's work arrays from one rebuild to the
// next, for the time loop: when the particles are the same ones, moved, the last Delaunay
// triangulation is repaired by edge flips rather than built again (mesh/delaunay_triangulation.hpp),
// and the mesh is the same, bit for bit, as a fresh build's. The ghost band starts where the
// last build's ended.
class VoronoiMeshBuilder {
 public:
  VoronoiMeshBuilder();
  ~VoronoiMeshBuilder();
  VoronoiMeshBuilder(VoronoiMeshBuilder&&) noexcept;
  VoronoiMeshBuilder& operator=(VoronoiMeshBuilder&&) noexcept;
  void build(const Particles& particles, const Domain& domain, Mesh& mesh, PointPositions& points);
  // Whether the last build repaired the triangulation before it (else it was made afresh).
  bool last_build_repaired() const;

 private:
  struct Workspace;
  std::unique_ptr<Workspace> workspace_;
};

}  // namespace tessera
