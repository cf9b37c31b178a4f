#pragma once
// What a run writes and how often (deck tables [output] and [[probe]]).
#include <string>
#include <vector>

namespace tessera {

// A Lagrangian probe: it follows the particle nearest `position` at t = 0 and records the
// named fields (diagnostics/particle_fields.hpp) at every history row.
struct ProbeSpec {
  std::string name;
  double x = 0.0, y = 0.0;  // [m], where the probe starts
  std::vector<std::string> fields;
};

struct OutputControl {
  double history_interval = 0.0;   // [s] between history.csv rows; 0 = every step
  double snapshot_interval = 0.0;  // [s] between snapshots; 0 = first and last only
  double checkpoint_interval = 0.0;  // [s] of simulated time between checkpoints; 0 = none by it
  double checkpoint_wall_interval = 0.0;  // [s] of wall time between checkpoints; 0 = none by it
                                          // (the deck's default: 600 s)
  std::vector<ProbeSpec> probes;   // written to probes.csv at the history interval
};

}  // namespace tessera
