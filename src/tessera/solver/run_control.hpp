#pragma once
// Run control: how far and how the stepper advances (deck table [run]).
#include <string>
#include <vector>

#include "tessera/solver/inflow_spec.hpp"
#include "tessera/solver/volume_matching.hpp"

namespace tessera {

enum class Reconstruction { first_order, muscl };

// How void particles move (section 3.5; docs/method.md, "Void particles").
enum class VoidMotion {
  kinematic,  // the void follows the material surfaces and its own neighbours; no void hydro
  paper,      // the void is a fluid with the hydro operator and the piston of eqs (47)-(48)
};

// The void: its motion, the control of the volumetric error of material cells at free
// surfaces with motion = paper (eq. 48: the void moves toward the material faster by H V_ERR,
// H = gain x (cell size) / flow_time; the kinematic void needs neither), and how many void
// particles there are.
struct VoidControl {
  VoidMotion motion = VoidMotion::kinematic;
  double gain = 20.0;       // C of eq. (48); the paper used 20 (eq. 49)
  double flow_time = 1.0;   // [s] the problem's characteristic flow time
  // At each rebuild, a void cell smaller than remove_fraction of its reference area is removed
  // and one larger than split_ratio times it is split in two (solver/void_population.hpp).
  double remove_fraction = 0.25;
  double split_ratio = 4.0;
  // A material cell at a free surface whose area exceeds m / rho by more than fill_above of
  // m / rho gets a void particle between it and its void neighbour (VoidPopulation::
  // fill_surfaces); 0: never.
  double fill_above = 0.5;
  // Whether void particles move into the cracks that open between spalled particles
  // (VoidPopulation::open_cracks); without, a crack stays as stretched cells.
  bool open_cracks = true;
};

struct RunControl {
  double end_time = 0.0;            // [s]
  double cfl = 0.4;                 // Courant number (docs/method.md, "Timestep")
  int mesh_rebuild_every = 1;       // N_recon (section 3.1)
  Reconstruction reconstruction = Reconstruction::muscl;
  std::string riemann_solver = "dukowicz";
  long max_steps = 10'000'000;      // a run that needs more stops with an error
  double dt_max_growth = 1.1;       // largest ratio dt^{n+1}/dt^n
  double dt_initial = 0.0;          // first step [s]; 0 = the CFL step
  double dt_min = 0.0;              // [s] a CFL step below this stops the run (health check)
  // A CFL step below this fraction of the run's largest so far has collapsed: the run stops
  // (health check).
  double dt_collapse = 1e-4;
  VoidControl void_control;
  VolumeMatchingControl volume_matching;
  // Faces between two different materials: welded (the paper's default) or frictionless, with
  // no shear and no tension (section 4.3's suggestion).
  bool frictionless_interfaces = false;
  // Walls with an inflow aperture (section 4.4); the rest of every wall is reflective.
  std::vector<InflowSpec> inflow;
};

}  // namespace tessera
