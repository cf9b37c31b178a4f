#pragma once
// Runs a Problem to its end time, writing what [output] asks for into one directory:
// history.csv, probes.csv, snapshot_NNNNN.h5 with their snapshots.xdmf index, checkpoint.h5
// (at the checkpoint interval, on SIGINT/SIGTERM and at the end) and density.png of the last
// state. The physics is all in Simulation; this only schedules and writes.
#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "tessera/core/error.hpp"
#include "tessera/problem/problem.hpp"
#include "tessera/solver/step_timings.hpp"

namespace tessera {

struct RunOptions {
  std::optional<std::filesystem::path> restart;  // a checkpoint to continue from
  bool quiet = false;                            // no progress reports
  bool progress_on_terminal = false;             // rewrite one progress line in place
};

struct RunSummary {
  long steps = 0;
  long rebuilds = 0;
  double time = 0.0;
  long particle_steps = 0;     // particles x steps taken by this invocation
  double wall_seconds = 0.0;   // of this invocation
  // (E + E_out - E0) / |E0|, E0 at t = 0, E_out what has gone through the sides
  double relative_energy_error = 0.0;
  double relative_mass_error = 0.0;  // likewise
  long outflow_removed = 0;          // particles that left through outflow sides
  double largest_surface_volume_error = 0.0;  // over the history rows of the whole run
  long void_removed = 0, void_added = 0;       // void particles, since t = 0
  long particles_merged = 0;                   // material particles merged into others, since t = 0
  int stop_signal = 0;  // SIGINT or SIGTERM when the run was asked to stop early, else 0
  StepTimings timings;  // wall time in each phase of the step, this invocation
};

// A run that went non-physical (status 3): the error, and the summary of the run up to it.
class RunFailed : public PhysicsError {
 public:
  RunFailed(const std::string& what, RunSummary summary)
      : PhysicsError(what), summary_(summary) {}
  const RunSummary& summary() const { return summary_; }

 private:
  RunSummary summary_;
};

// What a user should know of the deck before running it, found by making its first mesh (a
// warning each, one sentence saying what to change; run_problem prints them too): the materials
// whose first masses depart from what the deck gives them (Problem::specified_mass).
std::vector<std::string> setup_warnings(const Problem& problem);

// Progress goes to `progress`. A restart continues history.csv and probes.csv (truncated to
// what the checkpoint had written) and the snapshot numbering in `output_directory`.
// Throws PhysicsError when the run goes non-physical or exceeds run.max_steps, after writing
// failure_checkpoint.h5 and failure_snapshot.h5 of the failing state; the files written until
// then stay valid.
RunSummary run_problem(const Problem& problem, const std::filesystem::path& output_directory,
                       std::ostream& progress, const RunOptions& options = {});

}  // namespace tessera
