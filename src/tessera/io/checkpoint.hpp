#pragma once
// Checkpoints: one HDF5 file holding everything a run needs to continue bit for bit, the
// simulation's state (particles, the convected mesh, counters) and the output schedule.
//
// File layout (attribute tessera_checkpoint = format version 4):
//   /                 attributes time, last_dt, last_allowed_dt, plastic_work, steps, rebuilds,
//                     steps_since_rebuild, void_removed, void_added, outflow_removed
//   /boundary_flow/<name> mass, momentum_x, momentum_y, energy: 4 each, by side
//   /particles/<name> every Particles array, one entry per particle (attribute next_id)
//   /mesh/<name>      every Mesh array (attribute n_cells), the vertex weights included
//   /points/x, y      particle and ghost positions
//   /output           attributes snapshots_written, next_history, next_snapshot,
//                     next_checkpoint, history_bytes, probe_bytes, initial_mass,
//                     initial_total_energy, largest_surface_volume_error, problem_fingerprint;
//                     datasets snapshot_time,
//                     snapshot_step, snapshot_cells, snapshot_vertices, snapshot_topology
#include <cstdint>
#include <filesystem>
#include <vector>

#include "tessera/solver/simulation_state.hpp"

namespace tessera {

// Where a run's outputs stand: enough to carry on writing them as if uninterrupted.
struct OutputProgress {
  // The schedule [s], not clipped to the end time, so a run continued to a later end time
  // lands on the same output times as one run straight through.
  double next_history = 0.0, next_snapshot = 0.0, next_checkpoint = 0.0;
  // Bytes of history.csv and probes.csv written so far; a restart truncates them to this
  // length (dropping rows written after the checkpoint) and appends.
  std::uintmax_t history_bytes = 0, probe_bytes = 0;
  // The snapshots written so far, snapshot_00000.h5 onwards, for the XDMF index.
  struct Snapshot {
    double time = 0.0;
    long step = 0;
    long cells = 0, vertices = 0, topology_length = 0;
  };
  std::vector<Snapshot> snapshots;
  // For the end-of-run summary: the totals at t = 0 and the largest surface volumetric error
  // of any history row so far.
  double initial_mass = 0.0, initial_total_energy = 0.0;
  std::uint64_t problem_fingerprint = 0;  // of the problem the run began (run/problem_fingerprint.hpp)
  double largest_surface_volume_error = 0.0;
};

struct Checkpoint {
  SimulationState simulation;
  OutputProgress output;
};

// Written to a temporary name and renamed into place; throws InputError naming the file.
void write_checkpoint(const std::filesystem::path& path, const SimulationStateView& simulation,
                      const OutputProgress& output);

// Throws InputError naming the file if it is missing or not a Tessera checkpoint.
Checkpoint read_checkpoint(const std::filesystem::path& path);

}  // namespace tessera
