#include "tessera/io/run_driver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <ostream>

#include <fmt/format.h>

#include "tessera/core/error.hpp"
#include "tessera/diagnostics/totals.hpp"
#include "tessera/diagnostics/volume_error.hpp"
#include "tessera/io/checkpoint.hpp"
#include "tessera/io/history.hpp"
#include "tessera/io/history_columns.hpp"
#include "tessera/io/png_render.hpp"
#include "tessera/io/probes.hpp"
#include "tessera/io/progress_report.hpp"
#include "tessera/io/snapshot.hpp"
#include "tessera/io/stop_signal.hpp"
#include "tessera/solver/simulation.hpp"

namespace tessera {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// Times closer than this fraction of the end time count as equal (output landing).
constexpr double kTimeTolerance = 1e-12;
constexpr double kNever = std::numeric_limits<double>::infinity();

fs::path snapshot_path(const fs::path& directory, std::size_t number) {
  return directory / fmt::format("snapshot_{:05d}.h5", number);
}

// The first output times of a fresh run; an interval of 0 means every step for the history,
// and only at the end for snapshots and checkpoints.
OutputProgress fresh_schedule(const OutputControl& output) {
  OutputProgress progress;
  progress.next_history = output.history_interval;
  progress.next_snapshot = output.snapshot_interval > 0.0 ? output.snapshot_interval : kNever;
  progress.next_checkpoint =
      output.checkpoint_interval > 0.0 ? output.checkpoint_interval : kNever;
  return progress;
}

// Moves `next` past `time` by whole intervals (not at all for a zero interval).
void advance_schedule(double& next, double interval, double time, double tolerance) {
  while (interval > 0.0 && next <= time + tolerance) next += interval;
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

}  // namespace

RunSummary run_problem(const Problem& problem, const fs::path& output_directory,
                       std::ostream& progress_stream, const RunOptions& options) {
  const auto started = Clock::now();
  HistoryColumns columns(problem.materials, problem.particles, problem.run.inflow);
  std::error_code ec;
  std::filesystem::create_directories(output_directory, ec);
  if (ec)
    throw InputError(fmt::format("cannot create the output directory {}: {}",
                                 output_directory.string(), ec.message()));

  std::optional<Checkpoint> restart;
  if (options.restart) restart = read_checkpoint(*options.restart);
  OutputProgress progress = restart ? restart->output : fresh_schedule(problem.output);
  std::unique_ptr<Simulation> simulation = start_simulation(problem, restart);
  Simulation& sim = *simulation;
  const long first_step = sim.step_count();
  const double end_time = problem.run.end_time;
  const double tolerance = kTimeTolerance * end_time;
  const OutputControl& output = problem.output;

  const fs::path history_path = output_directory / "history.csv";
  auto history = restart ? std::make_unique<HistoryWriter>(history_path, columns.names(),
                                                           progress.history_bytes)
                         : std::make_unique<HistoryWriter>(history_path, columns.names());
  ProbeRecorder probes(output_directory / "probes.csv", output.probes, problem.particles,
                       restart ? std::optional(progress.probe_bytes) : std::nullopt);
  HistoryRow row;  // its columns are made once; each row only sets their values
  auto write_history = [&] {
    const double volume_error = largest_surface_volume_error(sim.mesh(), sim.particles());
    progress.largest_surface_volume_error =
        std::max(progress.largest_surface_volume_error, volume_error);
    row.step = sim.step_count();
    row.time = sim.time();
    row.dt = sim.last_dt();
    row.totals = compute_totals(sim.particles());
    columns.fill(row, sim.particles(), sim.plastic_work(), volume_error);
    history->write(row);
    probes.write(sim.time(), sim.particles());
  };
  SnapshotSeries series(output_directory / "snapshots.xdmf");
  for (std::size_t k = 0; k < progress.snapshots.size(); ++k) {
    const OutputProgress::Snapshot& s = progress.snapshots[k];
    series.add(SnapshotInfo{snapshot_path(output_directory, k), s.time, s.step,
                            static_cast<std::size_t>(s.cells), static_cast<std::size_t>(s.vertices),
                            static_cast<std::size_t>(s.topology_length)});
  }
  auto write_snapshot_to = [&](const fs::path& file) {
    return write_snapshot(file, sim.particles(), sim.mesh(), sim.materials(), sim.time(),
                          sim.step_count());
  };
  auto write_next_snapshot = [&] {
    const SnapshotInfo info =
        write_snapshot_to(snapshot_path(output_directory, progress.snapshots.size()));
    series.add(info);
    progress.snapshots.push_back({info.time, info.step, static_cast<long>(info.n_cells),
                                  static_cast<long>(info.n_vertices),
                                  static_cast<long>(info.topology_length)});
  };
  auto write_checkpoint_to = [&](const fs::path& file) {
    progress.history_bytes = history->bytes();
    progress.probe_bytes = probes.bytes();
    write_checkpoint(file, Checkpoint{sim.state(), progress});
  };

  if (!restart) {
    const Totals initial = compute_totals(sim.particles());
    progress.initial_mass = initial.mass;
    progress.initial_total_energy = initial.total_energy;
    write_history();
    write_next_snapshot();
  }
  ProgressReport report(progress_stream, options.progress_on_terminal, options.quiet,
                        sim.time(), end_time);
  if (!options.quiet)
    progress_stream << fmt::format(
        "tessera: {} particles, {} materials, {} t = {:.6g} s to {:.6g} s\n",
        sim.particles().size(), sim.materials().size(), restart ? "continuing from" : "from",
        sim.time(), end_time);

  RunSummary summary;
  const StopSignalHandler stop;
  while (sim.time() < end_time - tolerance) {
    try {
      if (sim.step_count() >= problem.run.max_steps)
        throw PhysicsError(fmt::format(
            "run.max_steps = {} reached at t = {:.6g} s, before run.end_time = {:.6g} s "
            "(last dt {:.3g} s)",
            problem.run.max_steps, sim.time(), end_time, sim.last_dt()));
      sim.step(std::min(end_time, progress.next_snapshot) - sim.time());
    } catch (const PhysicsError& e) {
      report.finish();
      const fs::path checkpoint = output_directory / "failure_checkpoint.h5";
      const fs::path snapshot = output_directory / "failure_snapshot.h5";
      try {
        write_checkpoint_to(checkpoint);
        write_snapshot_to(snapshot);
      } catch (const InputError& not_written) {
        throw PhysicsError(fmt::format("{}\n  (the failing state was not saved: {})", e.what(),
                                       not_written.what()));
      }
      throw PhysicsError(fmt::format("{}\n  the state at the failure is in {} and {}", e.what(),
                                     snapshot.string(), checkpoint.string()));
    }
    const bool at_end = sim.time() >= end_time - tolerance;
    if (sim.time() >= progress.next_history - tolerance || at_end) {
      write_history();
      advance_schedule(progress.next_history, output.history_interval, sim.time(), tolerance);
    }
    if (sim.time() >= progress.next_snapshot - tolerance || at_end) {
      write_next_snapshot();
      advance_schedule(progress.next_snapshot, output.snapshot_interval, sim.time(), tolerance);
    }
    if (sim.time() >= progress.next_checkpoint - tolerance) {
      write_checkpoint_to(output_directory / "checkpoint.h5");
      advance_schedule(progress.next_checkpoint, output.checkpoint_interval, sim.time(),
                       tolerance);
    }
    if (at_end || report.due())
      report.update({sim.time(), sim.step_count(), sim.last_dt(), sim.particles().size(),
                     sim.step_limiting_material()},
                    true);
    if (stop.received() != 0 && !at_end) {
      summary.stop_signal = stop.received();
      write_snapshot_to(output_directory / "stopped_snapshot.h5");
      break;
    }
  }
  report.finish();
  write_checkpoint_to(output_directory / "checkpoint.h5");

  RenderOptions picture;
  picture.title = fmt::format("density  t = {:.4g} s", sim.time());
  picture.unit = "kg/m^3";
  picture.blank_cells = sim.particles().is_void;
  picture.cell_material = sim.particles().material;
  render_cell_field_png(output_directory / "density.png", sim.mesh(), problem.domain,
                        sim.particles().density, picture);

  const Totals final = compute_totals(sim.particles());
  summary.steps = sim.step_count();
  summary.rebuilds = sim.rebuild_count();
  summary.void_removed = sim.void_removed();
  summary.void_added = sim.void_added();
  summary.time = sim.time();
  summary.particle_steps =
      (sim.step_count() - first_step) * static_cast<long>(sim.particles().size());
  summary.relative_energy_error = (final.total_energy - progress.initial_total_energy) /
                                  std::max(std::abs(progress.initial_total_energy), 1e-300);
  summary.relative_mass_error = (final.mass - progress.initial_mass) / progress.initial_mass;
  summary.largest_surface_volume_error = progress.largest_surface_volume_error;
  summary.wall_seconds = std::chrono::duration<double>(Clock::now() - started).count();
  return summary;
}

}  // namespace tessera
