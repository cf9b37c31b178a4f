#pragma once
// Everything a Simulation carries from one step to the next: with the deck's domain, materials
// and run control it determines the rest of the run bit for bit. Checkpoints store it
// (io/checkpoint.hpp); the mesh is part of it because between rebuilds the Voronoi vertices are
// convected, not rebuilt, so the particles alone do not determine the next step.
#include "tessera/core/particles.hpp"
#include "tessera/mesh/geometry.hpp"
#include "tessera/mesh/mesh.hpp"
#include "tessera/solver/boundary_flow.hpp"

namespace tessera {

// The state's scalars: the clock, the counters and what has left through the sides.
struct SimulationCounters {
  double time = 0.0;             // [s]
  double last_dt = 0.0;          // [s], the last step taken
  double last_allowed_dt = 0.0;  // [s], the last step before an output time cut it short,
                                 // which limits the growth of the next step
  double plastic_work = 0.0;     // [J per metre of depth]
  long steps = 0;
  long rebuilds = 0;
  int steps_since_rebuild = 0;
  long void_removed = 0, void_added = 0;  // void particles, since the start
  long particles_merged = 0;               // material particles merged into others, since the start
  long outflow_removed = 0;                // particles that left through outflow sides
  BoundaryFlow boundary_flow;              // what has left through each side
};

struct SimulationState {
  Particles particles;
  Mesh mesh;
  PointPositions points;  // particles then ghosts, as the mesh was last moved
  SimulationCounters counters;
};

// The same, borrowed from a running Simulation for a checkpoint (no copy of its arrays).
struct SimulationStateView {
  const Particles& particles;
  const Mesh& mesh;
  const PointPositions& points;
  SimulationCounters counters;
};

}  // namespace tessera
