#pragma once
// A warning when the stable step falls far below the run's largest: a cell is being crushed or
// squeezed against a wall, and the run crawls on until it recovers, or stops below
// run.dt_collapse (solver/simulation.hpp). The warning names the cell that sets the step, so
// that the user sees the cause before the run takes hours.
#include <optional>
#include <string>

#include "tessera/solver/run_control.hpp"
#include "tessera/solver/simulation.hpp"

namespace tessera {

class StepSlowdownWatch {
 public:
  // The stable step below this fraction of the run's largest starts a slowdown...
  static constexpr double kWarnBelow = 1e-2;
  // ...which ends when it is back above this fraction.
  static constexpr double kRecoveredAbove = 1e-1;

  // After a step: the warning's text when that step starts a slowdown, else nothing.
  std::optional<std::string> check(const Simulation& sim, const RunControl& run);
  // The same decision from the step's CFL step and the run's largest: true when this step
  // starts a slowdown (one warning per slowdown).
  bool starts_slowdown(double stable_dt, double largest_dt);

 private:
  bool slowed_ = false;
};

}  // namespace tessera
