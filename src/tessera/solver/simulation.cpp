#include "tessera/solver/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>

#include <fmt/format.h>

#include "tessera/core/error.hpp"
#include "tessera/core/first_index.hpp"
#include "tessera/mesh/voronoi_builder.hpp"
#include "tessera/solver/particle_motion.hpp"
#include "tessera/solver/thermodynamics.hpp"
#include "tessera/solver/timestep.hpp"
#include "tessera/solver/void_population.hpp"

namespace tessera {

namespace {

// Void particles now, or coming in through an inflow aperture.
bool has_void(const Particles& particles, const std::vector<InflowSpec>& inflow) {
  return std::find(particles.is_void.begin(), particles.is_void.end(), 1) !=
             particles.is_void.end() ||
         std::any_of(inflow.begin(), inflow.end(), [](const InflowSpec& s) { return s.is_void; });
}

// The most a kinematic void particle moves in one step, as a fraction of its cell's size.
constexpr double kVoidStepFraction = 0.5;

// The nearest a material particle comes to a wall, as a fraction of its own size sqrt(m / rho).
// A uniform compression normal to the wall by a factor r takes a wall particle from 0.5 of its
// size to 0.5 / sqrt(r): this acts only beyond r = 100, far past any shock of these materials
// (docs/method.md, "Particle motion").
constexpr double kWallStandoff = 0.05;

// How many times a build that left a power cell empty resets only the weights behind it
// before every weight goes back to 0 (Simulation::build_mesh).
constexpr int kLocalWeightResets = 3;

}  // namespace

Simulation::Simulation(const Domain& domain, MaterialTable materials, Particles particles,
                       const RunControl& run)
    : domain_(domain),
      materials_(std::move(materials)),
      particles_(std::move(particles)),
      run_(run),
      coordinates_(std::make_unique<PlanarCoordinates>()),
      hydro_(make_riemann_solver(run.riemann_solver), run.reconstruction, run.void_control,
             run.inflow),
      inflow_(run.inflow, domain),
      outflow_(domain) {
  note_what_the_problem_has();
  inflow_.add_layers(particles_, materials_);
  rebuild_mesh();
  const std::span<const double> volume = coordinates_->cell_volume(mesh_);
  for (std::size_t i = 0; i < particles_.size(); ++i) particles_.mass[i] = particles_.density[i] * volume[i];
  update_equation_of_state(particles_, materials_);
  check_state();
}

Simulation::Simulation(const Domain& domain, MaterialTable materials, SimulationState state,
                       const RunControl& run)
    : domain_(domain),
      materials_(std::move(materials)),
      particles_(std::move(state.particles)),
      run_(run),
      mesh_(std::move(state.mesh)),
      points_(std::move(state.points)),
      coordinates_(std::make_unique<PlanarCoordinates>()),
      hydro_(make_riemann_solver(run.riemann_solver), run.reconstruction, run.void_control,
             run.inflow),
      inflow_(run.inflow, domain),
      outflow_(domain),
      counters_(std::move(state.counters)) {
  note_what_the_problem_has();
}

void Simulation::note_what_the_problem_has() {
  for (const Material& m : materials_) {
    any_strength_ = any_strength_ || m.has_strength();
    any_failure_ = any_failure_ || m.failure.has_value();
  }
  has_void_ = has_void(particles_, run_.inflow);
}

SimulationStateView Simulation::state() const {
  return SimulationStateView{particles_, mesh_, points_, counters_};
}

void Simulation::rebuild_mesh() {
  build_mesh();
  ++counters_.rebuilds;
  counters_.steps_since_rebuild = 0;
}

// Particles that crossed a periodic seam come back through the other side, then the mesh is
// made (docs/method.md, "Boundaries").
void Simulation::build_mesh() {
  if (domain_.periodic_x() || domain_.periodic_y())
    for (std::size_t i = 0; i < particles_.size(); ++i) domain_.wrap(particles_.x[i], particles_.y[i]);
  // Neighbours that closed in since the weights were set left a power cell empty: the weights
  // of the particles behind it (the hidden ones and those that hide them) go back to 0 and the
  // mesh is built again; after kLocalWeightResets such tries every weight does (the Voronoi
  // mesh), and the next rebuilds set them again (solver/volume_matching.hpp).
  for (int attempt = 0;; ++attempt) {
    try {
      mesh_builder_.build(particles_, domain_, mesh_, points_);
      break;
    } catch (const EmptyPowerCell& empty) {
      if (attempt == kLocalWeightResets) {
        std::fill(particles_.power_weight.begin(), particles_.power_weight.end(), 0.0);
        mesh_builder_.build(particles_, domain_, mesh_, points_);
        break;
      }
      // The ghosts of this build are made before its triangulation: their sources are known.
      for (const int p : empty.points)
        if (p >= 0 && static_cast<std::size_t>(p) < mesh_.n_points())
          particles_.power_weight[mesh_.particle_of(p)] = 0.0;
    }
  }
  vertex_motion_.mesh_built(points_, mesh_);
  ++timings_.mesh_builds;
  if (!mesh_builder_.last_build_repaired()) ++timings_.fresh_triangulations;
}

// The fastest wave of each particle: the longitudinal elastic wave, c_L^2 = c^2 + 4 G / (3 rho)
// (docs/method.md, "Timestep"), the sound speed for a fluid.
void Simulation::update_signal_speed() {
  const auto n = static_cast<long>(particles_.size());
  signal_speed_.resize(n);
#pragma omp parallel for schedule(guided)
  for (long i = 0; i < n; ++i) {
    const Material& material = materials_[particles_.material[i]];
    const double c = particles_.sound_speed[i];
    if (!material.has_strength() || particles_.is_void[i]) {
      signal_speed_[i] = c;
      continue;
    }
    const double rho = particles_.density[i];
    const double mu = material.strength->shear_modulus(
        {rho, particles_.pressure[i], particles_.internal_energy[i], particles_.plastic_strain[i]});
    signal_speed_[i] = std::sqrt(c * c + 4.0 * mu / (3.0 * rho));
  }
}

// The CFL step; below run.dt_min, or below run.dt_collapse of the largest CFL step of the run
// so far, the run has stalled (a collapsing or tangling cell), and the error names the
// particle that limits the step. (The largest step is not in the checkpoint: after a restart
// it is the largest since.)
double Simulation::stable_timestep() {
  const StableStep stable =
      cfl_timestep(mesh_, *coordinates_, particles_, signal_speed_, run_.cfl, void_has_waves());
  limiting_cell_ = stable.cell;
  limiting_material_ = particles_.material[stable.cell];
  limiting_is_void_ = particles_.is_void[stable.cell] != 0;
  const double dt = stable.dt;
  largest_stable_dt_ = std::max(largest_stable_dt_, dt);
  last_stable_dt_ = dt;
  if (dt < run_.dt_collapse * largest_stable_dt_)
    throw PhysicsError(fmt::format(
        "step {}, t = {:.6g} s: the stable timestep collapsed to {:.6g} s, {:.3g} of the run's "
        "largest ({:.6g} s; the limit is run.dt_collapse = {:.3g}); it is set by {}",
        counters_.steps + 1, counters_.time, dt, dt / largest_stable_dt_, largest_stable_dt_,
        run_.dt_collapse,
        describe_step_limit()));
  if (dt >= run_.dt_min) return dt;
  throw PhysicsError(fmt::format(
      "step {}, t = {:.6g} s: the stable timestep {:.6g} s fell below run.dt_min = {:.6g} s; "
      "it is set by {}",
      counters_.steps + 1, counters_.time, dt, run_.dt_min, describe_step_limit()));
}

// The cell that limits the step: which particle and material, void or not, where, how its
// cell compares with its neighbours (crushed or not) and its signal and approach speeds.
std::string Simulation::describe_step_limit() const {
  if (limiting_material_ < 0 || signal_speed_.size() != particles_.size() ||
      mesh_.n_cells != particles_.size())
    return "no cell yet";
  const std::size_t i = limiting_cell_;
  double neighbour_area = 0.0;
  int neighbours = 0;
  for (int k = mesh_.cell_face_offset[i]; k < mesh_.cell_face_offset[i + 1]; ++k) {
    const int f = mesh_.cell_faces[k];
    if (mesh_.is_boundary_face(f)) continue;
    neighbour_area += mesh_.cell_area[mesh_.neighbour_particle(f, static_cast<int>(i))];
    ++neighbours;
  }
  const double ratio = neighbours > 0 ? mesh_.cell_area[i] * neighbours / neighbour_area : 1.0;
  const std::string kind = particles_.is_void[i] ? "void particle" : "particle";
  std::string shape = fmt::format("its cell is {:.3g} of its neighbours' mean area", ratio);
  if (ratio < 0.1)
    shape += particles_.is_void[i]
                 ? " (crushed void: raise [void] remove_fraction so it is removed sooner)"
                 : " (a crushed cell: refine the lattice there, or lower run.cfl)";
  const CellStepTerms terms =
      cell_step_terms(mesh_, *coordinates_, particles_, signal_speed_, i, void_has_waves());
  std::string speeds = fmt::format(
      "size {:.3g} m, signal speed {:.6g} m/s, approach speed {:.6g} m/s (the fastest normal "
      "velocity difference with a neighbour or a wall's image)",
      terms.size, terms.signal_speed, terms.approach_speed);
  if (terms.approach_speed > terms.signal_speed)
    speeds += ": the approach, not the waves, sets the step";
  // Pressed against a side: nearer to it than its own size sqrt(m / rho).
  std::string against;
  const NearestSide nearest = domain_.nearest_side(particles_.x[i], particles_.y[i]);
  if (nearest.distance < std::sqrt(particles_.volume(i)))
    against = fmt::format(", {:.3g} m from the {} {}", nearest.distance,
                          domain_.kind(nearest.side) == BoundaryKind::wall ? "wall" : "side",
                          side_name(nearest.side));
  return fmt::format("{} {} (material '{}') at ({:.6g}, {:.6g}) m{}: {}, {}", kind, i,
                     materials_[particles_.material[i]].name, particles_.x[i], particles_.y[i],
                     against, shape, speeds);
}

std::string Simulation::step_limiting_material() const {
  if (limiting_material_ < 0) return std::string();
  return fmt::format("{}{}", materials_[limiting_material_].name,
                     limiting_is_void_ ? " (void)" : "");
}

double Simulation::step(double max_dt) {
  PhaseClock clock;
  update_signal_speed();
  double dt = stable_timestep();
  if (counters_.steps == 0 && run_.dt_initial > 0.0) dt = std::min(dt, run_.dt_initial);
  if (counters_.last_allowed_dt > 0.0)
    dt = std::min(dt, run_.dt_max_growth * counters_.last_allowed_dt);
  // A step cut short to land on an output or end time says nothing of the stable step: the
  // growth limit of the next one starts from the step the limits allowed (docs/method.md,
  // "Timestep").
  const double allowed_dt = dt;
  dt = std::min(dt, max_dt);
  if (!(dt > 0.0) || !std::isfinite(dt))
    throw PhysicsError(fmt::format("the timestep became {} at step {}, t = {:.6g} s", dt,
                                   counters_.steps, counters_.time));
  keep_level_n_velocities();
  clock.lap(timings_.timestep);
  try {
    coupling_.prepare(mesh_, points_, particles_, run_.frictionless_interfaces, void_has_waves());
    clock.lap(timings_.coupling);
    hydro_.apply(dt, mesh_, points_, coupling_, *coordinates_, materials_, particles_);
    counters_.boundary_flow.add_pressure_fluxes(dt, mesh_, *coordinates_, particles_,
                                       hydro_.face_pressure(), hydro_.face_velocity());
    clock.lap(timings_.hydro);
    generator_velocity(mesh_, points_, hydro_.face_velocity(), hydro_.face_velocity_right(),
                       old_u_, old_v_, domain_, face_u_, face_v_);
    clock.lap(timings_.motion);
    if (any_strength_) {
      deviatoric_.apply(dt, mesh_, points_, coupling_, *coordinates_, materials_,
                        hydro_.face_velocity(), hydro_.face_parted(), particles_);
      counters_.boundary_flow.add_traction_fluxes(dt, mesh_, *coordinates_, particles_,
                                         deviatoric_.face_traction_x(),
                                         deviatoric_.face_traction_y(), deviatoric_.face_power());
      counters_.plastic_work += deviatoric_.plastic_work();
      clock.lap(timings_.deviatoric);
    }
  } catch (const PhysicsError& e) {
    throw PhysicsError(fmt::format("step {}, t = {:.6g} s: {}", counters_.steps + 1,
                                   counters_.time + dt, e.what()));
  }
  update_equation_of_state(particles_, materials_);
  if (any_failure_) apply_tensile_failure(particles_, materials_);
  clock.lap(timings_.thermodynamics);
  if (run_.void_control.motion == VoidMotion::kinematic)
    kinematic_void_.update_velocities(dt, mesh_, points_, *coordinates_, run_.inflow, particles_);
  move_particles(dt);
  counters_.time += dt;
  counters_.last_dt = dt;
  counters_.last_allowed_dt = allowed_dt;
  ++counters_.steps;
  check_state();
  clock.lap(timings_.motion);
  // The mesh of the next level: convect the vertices, or rebuild (always after new inflow
  // layers, section 4.4, and after particles left through an outflow).
  const bool particles_changed = exchange_boundary_particles();
  ++counters_.steps_since_rebuild;
  clock.lap(timings_.boundaries);
  const bool scheduled = counters_.steps_since_rebuild >= run_.mesh_rebuild_every;
  bool tangled = false;
  const bool rebuild = particles_changed || scheduled || !convect_mesh(dt, tangled);
  clock.lap(timings_.mesh_motion);
  if (rebuild) {
    ++(particles_changed ? timings_.rebuilds_particles_changed
       : scheduled       ? timings_.rebuilds_scheduled
       : tangled         ? timings_.rebuilds_tangled
                         : timings_.rebuilds_crushed_void);
    rebuild_next_mesh(!particles_changed);
    clock.lap(timings_.mesh_rebuild);
  }
  return dt;
}

// Particles leave through the outflow sides and inflow layers come in; true when any came or
// went (the mesh must then be built for the new set).
bool Simulation::exchange_boundary_particles() {
  const std::size_t left =
      outflow_.remove_particles_at_sides(mesh_, particles_, counters_.boundary_flow);
  if (particles_.size() == 0)
    throw PhysicsError(fmt::format(
        "step {}, t = {:.6g} s: every particle has left through the outflow sides; nothing is "
        "left to simulate (lower run.end_time)",
        counters_.steps, counters_.time));
  counters_.outflow_removed += static_cast<long>(left);
  const bool inflow_added =
      inflow_.add_layers(particles_, materials_, &counters_.boundary_flow) > 0;
  return left > 0 || inflow_added;
}

// The vertices convected to the particles' new positions, each face moved by its flux
// (mesh/vertex_motion.hpp). False when the mesh must be rebuilt instead: a material face
// turned over, or a void cell is being crushed (solver/void_population.hpp).
bool Simulation::convect_mesh(double dt, bool& tangled) {
  update_point_positions(particles_, mesh_, points_);
  // Kinematic void cells carry no fluxes: their faces with each other may invert between
  // rebuilds (mesh/geometry.hpp); the materials' faces may not.
  const bool kinematic_void = run_.void_control.motion == VoidMotion::kinematic;
  set_face_displacements(dt);
  tangled = !vertex_motion_.move(points_, face_displacement_,
                                 kinematic_void ? std::span<const std::uint8_t>(particles_.is_void)
                                                : std::span<const std::uint8_t>(),
                                 mesh_);
  return !tangled && !(has_void_ && void_population_.removal_due(mesh_, points_, *coordinates_,
                                                                 run_.void_control, particles_));
}

// The mesh built afresh for the particles where they are, with the void population adjusted
// and the power weights updated (each may build it again). `same_particles`: none came or went
// since the last build.
void Simulation::rebuild_next_mesh(bool same_particles) {
  // The same particles as the mesh's: keep the weights within its faces' margins at the
  // particles' present positions.
  if (run_.volume_matching.enabled && same_particles) {
    update_point_positions(particles_, mesh_, points_);
    volume_matching_.keep_margins(mesh_, points_, run_.volume_matching, particles_);
  }
  try {
    rebuild_mesh();
    // Material particles crowded together merge (solver/particle_merging.hpp); the mesh is then
    // made again for the new set.
    if (run_.volume_matching.merge_closer_than > 0.0) {
      const long merged = merging_.merge_crowded(mesh_, points_, *coordinates_, materials_,
                                                 run_.volume_matching.merge_closer_than, particles_);
      counters_.particles_merged += merged;
      if (merged > 0) build_mesh();
    }
    // Void particles squeezed out or spread thin are removed or split; the mesh is then made
    // again for the new set (solver/void_population.hpp).
    if (has_void_) {
      const VoidPopulationChange change =
          void_population_.adjust(mesh_, points_, *coordinates_, run_.void_control, particles_);
      counters_.void_removed += change.removed;
      counters_.void_added += change.added;
      if (change.any()) build_mesh();
    }
    if (run_.volume_matching.enabled) {
      const double largest_error = volume_matching_.update_weights(
          mesh_, points_, *coordinates_, run_.volume_matching, particles_);
      // Void too close for a weight to put the face where the mass says is moved aside.
      const long moved =
          has_void_ ? volume_matching_.move_void_aside(mesh_, points_, domain_, particles_) : 0;
      if (largest_error > run_.volume_matching.rebuild_above || moved > 0) build_mesh();
    }
  } catch (const PhysicsError& e) {
    throw PhysicsError(fmt::format("step {}, t = {:.6g} s: {}", counters_.steps, counters_.time,
                                   e.what()));
  }
}

// How far each face moves along its normal in the step, dt u*, as the flux moved the cells'
// thermodynamic volumes (eq. 29): the material's view at a free surface, the mean of the two
// sides' where a face parted; nothing (NaN) on the boundary and between kinematic void cells,
// where no flux holds the face (mesh/vertex_motion.hpp; the paper's void has fluxes).
void Simulation::set_face_displacements(double dt) {
  const auto n_faces = static_cast<long>(mesh_.n_faces());
  face_displacement_.resize(n_faces);
  const std::vector<double>& left_view = hydro_.face_velocity();
  const std::vector<double>& right_view = hydro_.face_velocity_right();
  const bool waves_in_void = void_has_waves();
#pragma omp parallel for schedule(guided)
  for (long f = 0; f < n_faces; ++f) {
    const int l = mesh_.face_left[f];
    const bool left_void = particles_.is_void[l] != 0;
    const bool right_void =
        !mesh_.is_boundary_face(f) && particles_.is_void[mesh_.particle_of(mesh_.face_right[f])] != 0;
    const bool held = !mesh_.is_boundary_face(f) && !(left_void && right_void && !waves_in_void);
    const double u = !held ? std::numeric_limits<double>::quiet_NaN()
                     : left_void == right_void ? 0.5 * (left_view[f] + right_view[f])
                     : left_void               ? right_view[f]
                                               : left_view[f];
    face_displacement_[f] = dt * u;
  }
}

// u^n, v^n for the particle motion of eq. (45), in threads (a plain copy is serial).
void Simulation::keep_level_n_velocities() {
  const auto n = static_cast<long>(particles_.size());
  old_u_.resize(n);
  old_v_.resize(n);
#pragma omp parallel for schedule(guided)
  for (long i = 0; i < n; ++i) {
    old_u_[i] = particles_.u[i];
    old_v_[i] = particles_.v[i];
  }
}

// eq. (45), x^{n+1} = x^n + dt (w^n + w^{n+1}) / 2, with w^n the particle's velocity at level n,
// which next to a wall follows the wall's kinematics (solver/particle_motion.hpp), and
// w^{n+1} = w^n + (u^{n+1} - u^n); away from walls w = u and this is eq. (45) exactly
// (docs/method.md, "Particle motion"). Kinematic void particles move with their own velocity
// (solver/void_motion.hpp).
void Simulation::move_particles(double dt) {
  const auto n = static_cast<long>(particles_.size());
  const bool kinematic_void = run_.void_control.motion == VoidMotion::kinematic;
  // A kinematic void particle's step costs more (its cell's size), and void and material lie
  // together in the index range: chunks on demand share the work out.
#pragma omp parallel for schedule(dynamic, 1024)
  for (long i = 0; i < n; ++i) {
    double dx, dy;
    const bool kinematic = kinematic_void && particles_.is_void[i];
    if (kinematic) {
      dx = 0.5 * dt * (old_u_[i] + particles_.u[i]);
      dy = 0.5 * dt * (old_v_[i] + particles_.v[i]);
      // The void has no timestep of its own: a void particle moves at most a fraction of its
      // cell's size in a step, lagging behind (and then removed) rather than jumping.
      const double limit =
          kVoidStepFraction * std::max(0.0, cell_size(mesh_, static_cast<std::size_t>(i)));
      const double distance = std::hypot(dx, dy);
      if (distance > limit) {
        dx *= limit / distance;
        dy *= limit / distance;
      }
    } else {
      dx = dt * (face_u_[i] + 0.5 * (particles_.u[i] - old_u_[i]));
      dy = dt * (face_v_[i] + 0.5 * (particles_.v[i] - old_v_[i]));
    }
    // Toward a wall a particle covers at most half its distance from it, so it never crosses:
    // a material particle squeezed against a wall (an ejected fragment thrown back onto the
    // inflow wall of the high-velocity impacts) stops short of it, where eq. (45) alone could
    // carry it through. Nor does a material particle come nearer than kWallStandoff of its own
    // size sqrt(m / rho): halving alone let particles squeezed onto a wall reach a round-off
    // distance from it, where their faces with their own images turn over. A kinematic void
    // particle keeps the same distance from an outflow side too (a material particle leaves
    // through one: solver/outflow_sides.hpp).
    const int first = mesh_.cell_face_offset[i];
    const int last_ghost_face = mesh_.cell_touches_ghost[i] ? mesh_.cell_face_offset[i + 1] : first;  // none to look at
    for (int k = first; k < last_ghost_face; ++k) {
      const int f = mesh_.cell_faces[k];
      if (!(kinematic ? mesh_.is_boundary_face(f) : mesh_.is_wall_face(f))) continue;
      const double nx = mesh_.face_normal_x[f], ny = mesh_.face_normal_y[f];  // outward
      const int g = mesh_.face_right[f];
      const double gap = 0.5 * ((points_.x[g] - points_.x[i]) * nx + (points_.y[g] - points_.y[i]) * ny);
      const double toward = dx * nx + dy * ny;
      const double standoff =
          kinematic ? 0.0 : kWallStandoff * std::sqrt(particles_.mass[i] / particles_.density[i]);
      const double allowed = std::max(0.0, std::min(0.5 * gap, gap - standoff));
      if (toward > allowed) {
        dx -= (toward - allowed) * nx;
        dy -= (toward - allowed) * ny;
      }
    }
    particles_.x[i] += dx;
    particles_.y[i] += dy;
  }
}

// The first particle (by index, whatever the thread count) whose state is not physical.
void Simulation::check_state() const {
  const auto n = static_cast<long>(particles_.size());
  const long first_bad = first_index_where(n, [&](long i) {
    const bool finite = std::isfinite(particles_.u[i]) && std::isfinite(particles_.v[i]) &&
                        std::isfinite(particles_.internal_energy[i]) &&
                        std::isfinite(particles_.pressure[i]) && std::isfinite(particles_.x[i]) &&
                        std::isfinite(particles_.y[i]);
    return !finite || !(particles_.density[i] > 0.0) || !(particles_.mass[i] > 0.0);
  });
  if (first_bad == n) return;
  const auto i = static_cast<std::size_t>(first_bad);
  throw PhysicsError(fmt::format(
      "step {}, t = {:.6g} s: particle {} (material '{}') at ({:.6g}, {:.6g}) m has a "
      "non-physical state: mass {:.6g} kg/m, density {:.6g} kg/m^3, internal energy {:.6g} "
      "J/kg, velocity "
      "({:.6g}, {:.6g}) m/s",
      counters_.steps, counters_.time, i, materials_[particles_.material[i]].name, particles_.x[i],
      particles_.y[i], particles_.mass[i], particles_.density[i],
      particles_.internal_energy[i], particles_.u[i], particles_.v[i]));
}

}  // namespace tessera
