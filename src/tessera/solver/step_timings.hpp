#pragma once
// Wall time spent in each phase of Simulation::step since the simulation was made, for the
// benchmarks (bench/) and performance work; never asserted in a test. Phases, in step order:
// the stable timestep, the face classification and least-squares factorisation, the hydro
// operator (with its boundary fluxes), the deviatoric operator, the equation of state, the
// particle and void motion, the outflow and inflow particles, and the mesh of the next level
// (convected, or rebuilt with its void population); and the two operators' parts.
#include <chrono>

namespace tessera {

// The hydro operator's three parts (section 3.3): the MUSCL reconstruction with its gradients
// and limiting, the Riemann problems of the faces, the flux update of the cells.
struct HydroTimings {
  double reconstruction = 0.0, riemann = 0.0, update = 0.0;  // [s]
};

// The deviatoric operator's parts (section 3.4): the two velocity-gradient fits, stage 1 (the
// predicted stress), stage 2 (the strength fluxes and the update) and stage 3 (the final stress).
struct DeviatoricTimings {
  double gradients = 0.0, predictor = 0.0, flux = 0.0, corrector = 0.0;  // [s]
};

struct StepTimings {
  double timestep = 0.0, coupling = 0.0, hydro = 0.0, deviatoric = 0.0, thermodynamics = 0.0;
  double motion = 0.0, boundaries = 0.0, mesh_motion = 0.0, mesh_rebuild = 0.0;  // [s]
  // The meshes built (a rebuild builds again when the void population changed) and how many of
  // those triangulated afresh instead of repairing the last triangulation.
  long mesh_builds = 0, fresh_triangulations = 0;
  // What called for each rebuild of the steps: particles that came or went (inflow layers,
  // outflow), the schedule (run.mesh_rebuild_every), a convected mesh that tangled, void
  // crushed past its removal share.
  long rebuilds_particles_changed = 0, rebuilds_scheduled = 0, rebuilds_tangled = 0,
       rebuilds_crushed_void = 0;
  // The two operators' phases split into their parts.
  HydroTimings hydro_parts;
  DeviatoricTimings deviatoric_parts;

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
