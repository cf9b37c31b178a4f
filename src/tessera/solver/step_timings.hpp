#pragma once
// Wall time spent in each phase of Simulation::step since the simulation was made, for the
// benchmarks (bench/) and performance work; never asserted in a test. Phases, in step order:
// the stable timestep, the face classification and least-squares factorisation, the hydro
// operator (with its boundary fluxes), the deviatoric operator, the equation of state, the
// particle and void motion, the outflow and inflow particles, and the mesh of the next level
// (convected, or rebuilt with its void population).
#include <chrono>

namespace tessera {

struct StepTimings {
  double timestep = 0.0, coupling = 0.0, hydro = 0.0, deviatoric = 0.0, thermodynamics = 0.0;
  double motion = 0.0, boundaries = 0.0, mesh_motion = 0.0, mesh_rebuild = 0.0;  // [s]
  // The meshes built (a rebuild builds again when the void population changed) and how many of
  // those triangulated afresh instead of repairing the last triangulation.
  long mesh_builds = 0, fresh_triangulations = 0;

  double total() const {
    return timestep + coupling + hydro + deviatoric + thermodynamics + motion + boundaries +
           mesh_motion + mesh_rebuild;
  }
};

// Adds the time since the last lap to a phase.
class PhaseClock {
 public:
  void lap(double& phase) {
    const auto now = std::chrono::steady_clock::now();
    phase += std::chrono::duration<double>(now - last_).count();
    last_ = now;
  }

 private:
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

}  // namespace tessera
