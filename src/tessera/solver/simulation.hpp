#pragma once
// The free-Lagrange time loop, one step as section 3.2 tells it:
//   1. mesh: the Voronoi mesh of level n (rebuilt every N_recon steps, or when tangled);
//   2. dt from the CFL condition;
//   3. hydrodynamic operator U^n -> U~ (eqs 27-30);
//   4. deviatoric operator U~ -> U^{n+1} in its three stages (eqs 31-44), for materials with
//      strength;
//   5. equation of state;
//   6. particles move with the average of old and new velocities (eq. 45), and the mesh
//      vertices move with them (section 3.1).
// The simulation never reads decks or writes files.
#include <memory>
#include <string>

#include "tessera/core/domain.hpp"
#include "tessera/core/particles.hpp"
#include "tessera/material/material.hpp"
#include "tessera/mesh/coordinates.hpp"
#include "tessera/mesh/geometry.hpp"
#include "tessera/mesh/mesh.hpp"
#include "tessera/mesh/vertex_motion.hpp"
#include "tessera/mesh/voronoi_builder.hpp"
#include "tessera/solver/boundary_flow.hpp"
#include "tessera/solver/cell_coupling.hpp"
#include "tessera/solver/deviatoric_operator.hpp"
#include "tessera/solver/hydro_operator.hpp"
#include "tessera/solver/inflow_aperture.hpp"
#include "tessera/solver/outflow_sides.hpp"
#include "tessera/solver/particle_merging.hpp"
#include "tessera/solver/run_control.hpp"
#include "tessera/solver/simulation_state.hpp"
#include "tessera/solver/step_timings.hpp"
#include "tessera/solver/void_motion.hpp"
#include "tessera/solver/void_population.hpp"

namespace tessera {

class Simulation {
 public:
  // Builds the first mesh and sets each particle's mass to density x its Voronoi cell area,
  // so that the thermodynamic and geometric volumes agree at the start (V_ERR = 0).
  Simulation(const Domain& domain, MaterialTable materials, Particles particles,
             const RunControl& run);
  // Continues from a saved state (a checkpoint) exactly as the saved run would have.
  Simulation(const Domain& domain, MaterialTable materials, SimulationState state,
             const RunControl& run);

  // One timestep, no longer than max_dt (used to land on output times). Returns dt.
  // Throws PhysicsError if the state goes non-physical or the stable step falls below
  // run.dt_min.
  double step(double max_dt);

  // The cell that set the last stable step, described for a person: particle, material, void
  // or not, where, crushed or not (for reports and errors).
  std::string describe_step_limit() const;
  // The name of the material whose cell limited the last step ("void" marked), for progress
  // lines; empty before the first step.
  std::string step_limiting_material() const;

  // Everything the next steps depend on, for a checkpoint: the arrays borrowed (valid until the
  // next step), the counters copied.
  SimulationStateView state() const;

  double time() const { return counters_.time; }
  long step_count() const { return counters_.steps; }
  long rebuild_count() const { return counters_.rebuilds; }
  // Plastic work done since the start [J per metre of depth]; it is part of the internal energy.
  double plastic_work() const { return counters_.plastic_work; }
  double last_dt() const { return counters_.last_dt; }
  // The CFL step of the last step (before any cap) and the largest of the run so far (since
  // the restart, after one).
  double last_stable_dt() const { return last_stable_dt_; }
  double largest_stable_dt() const { return largest_stable_dt_; }
  // Void particles removed and added since the start (solver/void_population.hpp).
  long void_removed() const { return counters_.void_removed; }
  long void_added() const { return counters_.void_added; }
  long particles_merged() const { return counters_.particles_merged; }
  // Particles (void or not) that have left through outflow sides since the start.
  long outflow_removed() const { return counters_.outflow_removed; }
  // What the materials have lost through each side since the start (solver/boundary_flow.hpp).
  const BoundaryFlow& boundary_flow() const { return counters_.boundary_flow; }
  const Particles& particles() const { return particles_; }
  const Mesh& mesh() const { return mesh_; }
  const PointPositions& points() const { return points_; }
  const MaterialTable& materials() const { return materials_; }
  const Domain& domain() const { return domain_; }
  const RunControl& run_control() const { return run_; }
  const Coordinates& coordinates() const { return *coordinates_; }
  // Wall time per phase of step() since this simulation was made (solver/step_timings.hpp).
  StepTimings timings() const {
    StepTimings all = timings_;
    all.hydro_parts = hydro_.timings();
    all.deviatoric_parts = deviatoric_.timings();
    return all;
  }

 private:
  // The paper's void (section 3.5) carries waves and fluxes and has a timestep of its own; the
  // kinematic void does not.
  bool void_has_waves() const { return run_.void_control.motion == VoidMotion::paper; }
  void note_what_the_problem_has();  // any_strength_, any_failure_, has_void_
  void rebuild_mesh();
  void build_mesh();
  bool exchange_boundary_particles();
  // Moves the mesh to the next level; false when it must be rebuilt instead (`tangled` says
  // whether for a tangle or for crushed void).
  bool convect_mesh(double dt, bool& tangled);
  void rebuild_next_mesh(bool same_particles);
  void keep_level_n_velocities();
  void move_particles(double dt);
  void set_face_displacements(double dt);
  void check_state() const;
  void update_signal_speed();
  double stable_timestep();  // also records the cell that sets it

  Domain domain_;
  MaterialTable materials_;
  Particles particles_;
  RunControl run_;
  Mesh mesh_;
  PointPositions points_;
  VoronoiMeshBuilder mesh_builder_;
  VertexMotion vertex_motion_;
  std::vector<double> face_displacement_;  // dt u* per face, for the vertex motion
  CellCoupling coupling_;
  std::unique_ptr<const Coordinates> coordinates_;  // planar (mesh/coordinates.hpp)
  HydroOperator hydro_;
  DeviatoricOperator deviatoric_;
  InflowAperture inflow_;
  OutflowSides outflow_;
  KinematicVoid kinematic_void_;
  VoidPopulation void_population_;
  ParticleMerging merging_;
  VolumeMatching volume_matching_;
  bool any_strength_ = false;
  bool any_failure_ = false;  // some material can spall ([material.failure])
  bool has_void_ = false;  // void particles now or through an inflow
  std::vector<double> old_u_, old_v_;
  std::vector<double> face_u_, face_v_;  // generator velocity at level n (particle_motion.hpp)
  std::vector<double> signal_speed_;  // longitudinal wave speed per particle
  std::size_t limiting_cell_ = 0;     // the cell that set the last stable step,
  int limiting_material_ = -1;        // its material (-1 before the first step)
  bool limiting_is_void_ = false;
  double largest_stable_dt_ = 0.0;    // the largest CFL step so far (run.dt_collapse)
  double last_stable_dt_ = 0.0;       // the CFL step of the last step
  SimulationCounters counters_;  // the clock, the step and void counts, the boundary flow
  StepTimings timings_;
};

}  // namespace tessera
