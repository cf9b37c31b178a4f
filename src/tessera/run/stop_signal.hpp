#pragma once
// SIGINT and SIGTERM ask a run to stop cleanly: the handler only records the signal;
// run_problem finishes the current step, writes a checkpoint and a snapshot, and returns.
namespace tessera {

// Installs the handlers for the lifetime of the object and restores the previous ones after.
class StopSignalHandler {
 public:
  StopSignalHandler();
  ~StopSignalHandler();
  StopSignalHandler(const StopSignalHandler&) = delete;
  StopSignalHandler& operator=(const StopSignalHandler&) = delete;

  // The signal received since installation (SIGINT or SIGTERM), or 0.
  int received() const;
};

}  // namespace tessera
