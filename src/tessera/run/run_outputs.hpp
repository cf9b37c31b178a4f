#pragma once
// What a run writes into its output directory, and when: history.csv and probes.csv rows at
// the history interval, snapshot_NNNNN.h5 with their snapshots.xdmf index at the snapshot
// interval, checkpoint.h5 at the checkpoint intervals (of simulated and of wall time),
// density.png of the last state. Where the schedule stands (io/checkpoint.hpp's
// OutputProgress) goes into every checkpoint, so a restarted run carries on writing as if
// uninterrupted.
#include <chrono>
#include <filesystem>
#include <memory>

#include "tessera/io/checkpoint.hpp"
#include "tessera/io/history.hpp"
#include "tessera/io/history_columns.hpp"
#include "tessera/io/probes.hpp"
#include "tessera/io/snapshot.hpp"
#include "tessera/problem/problem.hpp"
#include "tessera/solver/simulation.hpp"

namespace tessera {

// Times closer than this fraction of the end time count as equal (outputs land on their times).
inline constexpr double kTimeTolerance = 1e-12;

class RunOutputs {
 public:
  // A fresh run (restart == nullptr) creates history.csv and probes.csv and schedules every
  // output from t = 0; a restart truncates both files to what its checkpoint had written and
  // continues the snapshot numbering. Throws InputError when a file cannot be written.
  RunOutputs(const Problem& problem, HistoryColumns columns, std::filesystem::path directory,
             const OutputProgress* restart);

  // The first history row and snapshot_00000.h5 of a fresh run; records the initial totals.
  void write_initial(const Simulation& sim);
  // Whatever is due at the simulation's time (history and snapshot always at the end).
  void write_due(const Simulation& sim, bool at_end);
  // The time the next snapshot is due: the step must not pass it.
  double next_snapshot_time() const { return progress_.next_snapshot; }

  SnapshotInfo write_snapshot(const Simulation& sim, const std::filesystem::path& file) const;
  void write_checkpoint(const Simulation& sim, const std::filesystem::path& file);
  void write_picture(const Simulation& sim) const;  // density.png

  const std::filesystem::path& directory() const { return directory_; }
  const OutputProgress& progress() const { return progress_; }

 private:
  void write_history(const Simulation& sim);
  void write_next_snapshot(const Simulation& sim);

  const Problem& problem_;
  std::filesystem::path directory_;
  double tolerance_;  // [s]
  OutputProgress progress_;
  HistoryColumns columns_;
  HistoryRow row_;  // its columns are made once; each row only sets their values
  std::unique_ptr<HistoryWriter> history_;
  ProbeRecorder probes_;
  SnapshotSeries series_;
  std::chrono::steady_clock::time_point last_checkpoint_;  // of the wall clock, for its interval
};

}  // namespace tessera
