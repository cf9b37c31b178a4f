#pragma once
// The progress of a run on stderr: on a terminal one line rewritten in place (carriage return)
// a few times a second; otherwise a plain line every few seconds, for log files.
#include <chrono>
#include <cstddef>
#include <iosfwd>
#include <string>

namespace tessera {

struct ProgressPoint {
  double time = 0.0;  // [s] simulated
  long step = 0;
  double dt = 0.0;  // [s]
  std::size_t particles = 0;
  std::string limited_by;  // the material whose cell limits the step ("" = not said)
};

class ProgressReport {
 public:
  // Nothing is written when `quiet`. `start_time` is where a restarted run began, for the ETA.
  ProgressReport(std::ostream& out, bool terminal, bool quiet, double start_time,
                 double end_time);
  // Whether a report is due now.
  bool due() const;
  // Reports when due (or when `force`).
  void update(const ProgressPoint& point, bool force = false);
  // Ends the updating line, so what follows starts on a fresh one.
  void finish();

 private:
  using Clock = std::chrono::steady_clock;
  std::ostream& out_;
  bool terminal_, quiet_;
  double start_time_, end_time_;
  Clock::time_point started_, last_report_;
  bool line_open_ = false;
};

}  // namespace tessera
