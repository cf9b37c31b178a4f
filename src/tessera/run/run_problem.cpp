#include "tessera/run/run_problem.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "tessera/core/error.hpp"
#include "tessera/run/problem_fingerprint.hpp"
#include "tessera/diagnostics/totals.hpp"
#include "tessera/io/checkpoint.hpp"
#include "tessera/io/history_columns.hpp"
#include "tessera/io/progress_report.hpp"
#include "tessera/run/run_outputs.hpp"
#include "tessera/run/step_slowdown.hpp"
#include "tessera/run/stop_signal.hpp"
#include "tessera/solver/simulation.hpp"

namespace tessera {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

void create_output_directory(const fs::path& directory) {
  std::error_code ec;
  fs::create_directories(directory, ec);
  if (ec)
    throw InputError(fmt::format("cannot create the output directory {}: {}", directory.string(),
                                 ec.message()));
}

std::unique_ptr<Simulation> start_simulation(const Problem& problem,
                                             std::optional<Checkpoint>& restart) {
  if (!restart)
    return std::make_unique<Simulation>(problem.domain, problem.materials, problem.particles,
                                        problem.run);
  for (int m : restart->simulation.particles.material)
    if (m < 0 || static_cast<std::size_t>(m) >= problem.materials.size())
      throw InputError(fmt::format(
          "the checkpoint's particles use material {}, but the deck defines {} materials", m,
          problem.materials.size()));
  return std::make_unique<Simulation>(problem.domain, problem.materials,
                                      std::move(restart->simulation), problem.run);
}

// One step, no further than the next snapshot time and the end time. A PhysicsError (the run
// went non-physical, or needs more than run.max_steps) is thrown on after the failing state is
// saved as failure_checkpoint.h5 and failure_snapshot.h5, naming them.
void step_or_save_failure(Simulation& sim, const RunControl& run, RunOutputs& outputs,
                          ProgressReport& report) {
  try {
    if (sim.step_count() >= run.max_steps)
      throw PhysicsError(fmt::format(
          "run.max_steps = {} reached at t = {:.6g} s, before run.end_time = {:.6g} s "
          "(last dt {:.3g} s)",
          run.max_steps, sim.time(), run.end_time, sim.last_dt()));
    sim.step(std::min(run.end_time, outputs.next_snapshot_time()) - sim.time());
  } catch (const PhysicsError& e) {
    report.finish();
    const fs::path checkpoint = outputs.directory() / "failure_checkpoint.h5";
    const fs::path snapshot = outputs.directory() / "failure_snapshot.h5";
    try {
      outputs.write_checkpoint(sim, checkpoint);
      outputs.write_snapshot(sim, snapshot);
    } catch (const InputError& not_written) {
      throw PhysicsError(fmt::format("{}\n  (the failing state was not saved: {})", e.what(),
                                     not_written.what()));
    }
    throw PhysicsError(fmt::format("{}\n  the state at the failure is in {} and {}", e.what(),
                                   snapshot.string(), checkpoint.string()));
  }
}

// A material's first mass further than this fraction from the deck's is warned of.
constexpr double kSpecifiedMassTolerance = 5e-3;

// The materials whose first masses (density x first Voronoi cell, the deck's own particles)
// depart from what the deck gives them (Problem::specified_mass), each as one sentence saying
// what to change (docs/method.md, "Initial masses").
std::vector<std::string> mass_warnings(const Problem& problem, const Simulation& sim) {
  const Particles& p = sim.particles();
  std::vector<double> first_mass(problem.specified_mass.size(), 0.0);
  const auto deck_particles = static_cast<long>(problem.particles.size());
  for (std::size_t i = 0; i < p.size(); ++i)
    if (!p.is_void[i] && p.id[i] < deck_particles)  // not an inflow's
      first_mass[static_cast<std::size_t>(p.material[i])] += p.mass[i];
  std::vector<std::string> warnings;
  for (std::size_t m = 0; m < first_mass.size(); ++m) {
    const double specified = problem.specified_mass[m];
    if (!(specified > 0.0)) continue;
    const double relative = (first_mass[m] - specified) / specified;
    if (std::abs(relative) <= kSpecifiedMassTolerance) continue;
    warnings.push_back(fmt::format(
        "material '{}' holds {:.2g} % {} mass than its regions give it ({:.6g} against {:.6g} "
        "kg/m, density x the area of each region's shape that is its own): each particle's "
        "mass is density x its first Voronoi cell, and where the region meets a lattice of "
        "another spacing or alignment (another material's or the void's) the cells' faces are "
        "not on its boundary. Give the regions it touches its spacing, lined up with its "
        "lattice (from the lower corner of the shape's bounding box, a square lattice's points "
        "lie at (i + 1/2) h, a hexagonal lattice's rows at (j + 1/2) h sqrt(3)/2, odd rows "
        "shifted by h/2), or a lattice that fills the shape (a box a whole number of spacings "
        "wide and high)",
        problem.materials[m].name, 100.0 * std::abs(relative), relative > 0.0 ? "more" : "less",
        first_mass[m], specified));
  }
  return warnings;
}

RunSummary summarize(const Simulation& sim, const OutputProgress& progress, long first_step) {
  const Totals final = compute_totals(sim.particles());
  RunSummary summary;
  summary.steps = sim.step_count();
  summary.rebuilds = sim.rebuild_count();
  summary.void_removed = sim.void_removed();
  summary.void_added = sim.void_added();
  summary.particles_merged = sim.particles_merged();
  summary.time = sim.time();
  summary.particle_steps =
      (sim.step_count() - first_step) * static_cast<long>(sim.particles().size());
  // What went through the sides (outflows, inflows, pistons) is part of the balance.
  const BoundaryFlow& flow = sim.boundary_flow();
  summary.outflow_removed = sim.outflow_removed();
  summary.relative_energy_error =
      (final.total_energy + flow.total_energy() - progress.initial_total_energy) /
      std::max(std::abs(progress.initial_total_energy), 1e-300);
  summary.relative_mass_error =
      (final.mass + flow.total_mass() - progress.initial_mass) / progress.initial_mass;
  summary.largest_surface_volume_error = progress.largest_surface_volume_error;
  summary.timings = sim.timings();
  return summary;
}

}  // namespace

std::vector<std::string> setup_warnings(const Problem& problem) {
  const Simulation sim(problem.domain, problem.materials, problem.particles, problem.run);
  return mass_warnings(problem, sim);
}

RunSummary run_problem(const Problem& problem, const fs::path& output_directory,
                       std::ostream& progress_stream, const RunOptions& options) {
  const auto started = Clock::now();
  HistoryColumns columns(problem.materials, problem.particles, problem.run.inflow, problem.domain);
  create_output_directory(output_directory);

  std::optional<Checkpoint> restart;
  if (options.restart) {
    restart = read_checkpoint(*options.restart);
    if (restart->output.problem_fingerprint != problem_fingerprint(problem))
      throw InputError(fmt::format(
          "checkpoint '{}' was written by a run of a different problem: its domain, "
          "boundaries, materials, inflows or initial particles differ from those of deck '{}' "
          "with these --set overrides; continue it with the deck and overrides it began with "
          "(only the end time, CFL number, output intervals and the like may change)",
          options.restart->string(), problem.name));
  }
  std::unique_ptr<Simulation> simulation = start_simulation(problem, restart);
  Simulation& sim = *simulation;
  const long first_step = sim.step_count();
  const double end_time = problem.run.end_time;
  const double tolerance = kTimeTolerance * end_time;

  RunOutputs outputs(problem, std::move(columns), output_directory,
                     restart ? &restart->output : nullptr);
  if (!restart) outputs.write_initial(sim);
  ProgressReport report(progress_stream, options.progress_on_terminal, options.quiet,
                        sim.time(), end_time);
  if (!options.quiet)
    progress_stream << fmt::format(
        "tessera: {} particles, {} materials, {} t = {:.6g} s to {:.6g} s\n",
        sim.particles().size(), sim.materials().size(), restart ? "continuing from" : "from",
        sim.time(), end_time);

  if (!restart)
    for (const std::string& warning : mass_warnings(problem, sim))
      progress_stream << "tessera: warning: " << warning << '\n';
  int stop_signal = 0;
  const StopSignalHandler stop;
  StepSlowdownWatch slowdown;
  while (sim.time() < end_time - tolerance) {
    try {
      step_or_save_failure(sim, problem.run, outputs, report);
    } catch (const PhysicsError& e) {
      report.finish();
      RunSummary summary = summarize(sim, outputs.progress(), first_step);
      summary.wall_seconds = std::chrono::duration<double>(Clock::now() - started).count();
      throw RunFailed(e.what(), summary);
    }
    if (const std::optional<std::string> warning = slowdown.check(sim, problem.run)) {
      report.finish();
      progress_stream << "tessera: warning: " << *warning << '\n';
    }
    const bool at_end = sim.time() >= end_time - tolerance;
    outputs.write_due(sim, at_end);
    if (at_end || report.due())
      report.update({sim.time(), sim.step_count(), sim.last_dt(), sim.particles().size(),
                     sim.step_limiting_material()},
                    true);
    if (stop.received() != 0 && !at_end) {
      stop_signal = stop.received();
      outputs.write_snapshot(sim, output_directory / "stopped_snapshot.h5");
      break;
    }
  }
  report.finish();
  outputs.write_checkpoint(sim, output_directory / "checkpoint.h5");
  outputs.write_picture(sim);

  RunSummary summary = summarize(sim, outputs.progress(), first_step);
  summary.stop_signal = stop_signal;
  summary.wall_seconds = std::chrono::duration<double>(Clock::now() - started).count();
  return summary;
}

}  // namespace tessera
