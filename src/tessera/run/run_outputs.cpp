#include "tessera/run/run_outputs.hpp"

#include <algorithm>
#include <cstddef>
#include <limits>
#include <optional>
#include <utility>

#include <fmt/format.h>

#include "tessera/diagnostics/totals.hpp"
#include "tessera/diagnostics/volume_error.hpp"
#include "tessera/io/png_render.hpp"
#include "tessera/run/problem_fingerprint.hpp"

namespace tessera {

namespace {

namespace fs = std::filesystem;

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

std::unique_ptr<HistoryWriter> open_history(const fs::path& path,
                                            const std::vector<std::string>& columns,
                                            const OutputProgress* restart) {
  if (restart) return std::make_unique<HistoryWriter>(path, columns, restart->history_bytes);
  return std::make_unique<HistoryWriter>(path, columns);
}

}  // namespace

RunOutputs::RunOutputs(const Problem& problem, HistoryColumns columns, fs::path directory,
                       const OutputProgress* restart)
    : problem_(problem),
      directory_(std::move(directory)),
      tolerance_(kTimeTolerance * problem.run.end_time),
      progress_(restart ? *restart : fresh_schedule(problem.output)),
      columns_(std::move(columns)),
      history_(open_history(directory_ / "history.csv", columns_.names(), restart)),
      probes_(directory_ / "probes.csv", problem.output.probes, problem.particles,
              restart ? std::optional(restart->probe_bytes) : std::nullopt),
      series_(directory_ / "snapshots.xdmf"),
      last_checkpoint_(std::chrono::steady_clock::now()) {
  if (!restart) progress_.problem_fingerprint = problem_fingerprint(problem);
  for (std::size_t k = 0; k < progress_.snapshots.size(); ++k) {
    const OutputProgress::Snapshot& s = progress_.snapshots[k];
    series_.add(SnapshotInfo{snapshot_path(directory_, k), s.time, s.step,
                             static_cast<std::size_t>(s.cells),
                             static_cast<std::size_t>(s.vertices),
                             static_cast<std::size_t>(s.topology_length)});
  }
}

void RunOutputs::write_initial(const Simulation& sim) {
  const Totals initial = compute_totals(sim.particles());
  progress_.initial_mass = initial.mass;
  progress_.initial_total_energy = initial.total_energy;
  write_history(sim);
  write_next_snapshot(sim);
}

void RunOutputs::write_due(const Simulation& sim, bool at_end) {
  const OutputControl& output = problem_.output;
  const double time = sim.time();
  if (time >= progress_.next_history - tolerance_ || at_end) {
    write_history(sim);
    advance_schedule(progress_.next_history, output.history_interval, time, tolerance_);
  }
  if (time >= progress_.next_snapshot - tolerance_ || at_end) {
    write_next_snapshot(sim);
    advance_schedule(progress_.next_snapshot, output.snapshot_interval, time, tolerance_);
  }
  const std::chrono::duration<double> since_checkpoint =
      std::chrono::steady_clock::now() - last_checkpoint_;
  const bool wall_due = output.checkpoint_wall_interval > 0.0 &&
                        since_checkpoint.count() >= output.checkpoint_wall_interval;
  if (time >= progress_.next_checkpoint - tolerance_ || wall_due) {
    write_checkpoint(sim, directory_ / "checkpoint.h5");
    advance_schedule(progress_.next_checkpoint, output.checkpoint_interval, time, tolerance_);
    last_checkpoint_ = std::chrono::steady_clock::now();
  }
}

void RunOutputs::write_history(const Simulation& sim) {
  const double volume_error = largest_surface_volume_error(sim.mesh(), sim.coordinates(), sim.particles());
  progress_.largest_surface_volume_error =
      std::max(progress_.largest_surface_volume_error, volume_error);
  row_.step = sim.step_count();
  row_.time = sim.time();
  row_.dt = sim.last_dt();
  row_.totals = compute_totals(sim.particles());
  columns_.fill(row_, sim.particles(), sim.plastic_work(), volume_error, sim.boundary_flow());
  history_->write(row_);
  probes_.write(sim.time(), sim.particles());
}

SnapshotInfo RunOutputs::write_snapshot(const Simulation& sim, const fs::path& file) const {
  return tessera::write_snapshot(file, sim.particles(), sim.mesh(), sim.coordinates(),
                                 sim.materials(), sim.time(), sim.step_count());
}

void RunOutputs::write_next_snapshot(const Simulation& sim) {
  const SnapshotInfo info =
      write_snapshot(sim, snapshot_path(directory_, progress_.snapshots.size()));
  series_.add(info);
  progress_.snapshots.push_back({info.time, info.step, static_cast<long>(info.n_cells),
                                 static_cast<long>(info.n_vertices),
                                 static_cast<long>(info.topology_length)});
}

void RunOutputs::write_checkpoint(const Simulation& sim, const fs::path& file) {
  progress_.history_bytes = history_->bytes();
  progress_.probe_bytes = probes_.bytes();
  tessera::write_checkpoint(file, sim.state(), progress_);
}

void RunOutputs::write_picture(const Simulation& sim) const {
  RenderOptions picture;
  picture.title = fmt::format("density  t = {:.4g} s", sim.time());
  picture.unit = "kg/m^3";
  picture.blank_cells = sim.particles().is_void;
  picture.cell_material = sim.particles().material;
  render_cell_field_png(directory_ / "density.png", sim.mesh(), problem_.domain,
                        sim.particles().density, picture);
}

}  // namespace tessera
