#include "tessera/run/step_slowdown.hpp"

#include <fmt/format.h>

namespace tessera {

bool StepSlowdownWatch::starts_slowdown(double stable_dt, double largest_dt) {
  if (!(largest_dt > 0.0)) return false;
  const double share = stable_dt / largest_dt;
  if (slowed_) {
    if (share > kRecoveredAbove) slowed_ = false;
    return false;
  }
  slowed_ = share < kWarnBelow;
  return slowed_;
}

std::optional<std::string> StepSlowdownWatch::check(const Simulation& sim, const RunControl& run) {
  const double stable = sim.last_stable_dt(), largest = sim.largest_stable_dt();
  if (!starts_slowdown(stable, largest)) return std::nullopt;
  return fmt::format(
      "step {}, t = {:.6g} s: the stable step {:.3g} s is {:.2g} of the run's largest ({:.3g} s); "
      "it is set by {}. The run goes on; it stops if the step falls below run.dt_collapse = "
      "{:.3g} of the largest",
      sim.step_count(), sim.time(), stable, stable / largest, largest, sim.describe_step_limit(),
      run.dt_collapse);
}

}  // namespace tessera
