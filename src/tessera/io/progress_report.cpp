#include "tessera/io/progress_report.hpp"

#include <ostream>
#include <string>

#include <fmt/format.h>

namespace tessera {

namespace {

constexpr double kTerminalSeconds = 0.2;  // between rewrites of the terminal line
constexpr double kLogSeconds = 5.0;       // between plain lines

std::string clock_time(double seconds) {
  if (!(seconds >= 0.0) || seconds > 1e8) return "?";
  const long s = static_cast<long>(seconds + 0.5);
  return fmt::format("{}:{:02d}:{:02d}", s / 3600, static_cast<int>(s / 60 % 60),
                     static_cast<int>(s % 60));
}

}  // namespace

ProgressReport::ProgressReport(std::ostream& out, bool terminal, bool quiet, double start_time,
                               double end_time)
    : out_(out),
      terminal_(terminal),
      quiet_(quiet),
      start_time_(start_time),
      end_time_(end_time),
      started_(Clock::now()),
      last_report_(started_) {}

bool ProgressReport::due() const {
  if (quiet_) return false;
  const double since_last = std::chrono::duration<double>(Clock::now() - last_report_).count();
  return since_last >= (terminal_ ? kTerminalSeconds : kLogSeconds);
}

void ProgressReport::update(const ProgressPoint& point, bool force) {
  if (quiet_) return;
  const auto now = Clock::now();
  const double since_last = std::chrono::duration<double>(now - last_report_).count();
  if (!force && since_last < (terminal_ ? kTerminalSeconds : kLogSeconds)) return;
  last_report_ = now;
  const double wall = std::chrono::duration<double>(now - started_).count();
  const double done = (point.time - start_time_) / (end_time_ - start_time_);
  const double eta = done > 0.0 ? wall * (1.0 - done) / done : -1.0;
  const std::string line = fmt::format(
      "t = {:.4e} s ({:5.1f}%)  step {}  dt = {:.3e} s{}  {} particles  wall {}  ETA {}",
      point.time, 100.0 * point.time / end_time_, point.step, point.dt,
      point.limited_by.empty() ? std::string() : fmt::format(" ({})", point.limited_by),
      point.particles, clock_time(wall), clock_time(eta));
  if (terminal_) {
    out_ << '\r' << line << "\x1b[K";  // erase what a longer previous line left
    line_open_ = true;
  } else {
    out_ << line << '\n';
  }
  out_.flush();
}

void ProgressReport::finish() {
  if (line_open_) out_ << '\n';
  line_open_ = false;
  out_.flush();
}

}  // namespace tessera
