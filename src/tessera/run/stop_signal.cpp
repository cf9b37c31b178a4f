#include "tessera/run/stop_signal.hpp"

#include <csignal>

namespace tessera {

namespace {

volatile std::sig_atomic_t stop_signal = 0;
void (*previous_interrupt)(int) = SIG_DFL;
void (*previous_terminate)(int) = SIG_DFL;

extern "C" void record_stop_signal(int signal) { stop_signal = signal; }

}  // namespace

StopSignalHandler::StopSignalHandler() {
  stop_signal = 0;
  previous_interrupt = std::signal(SIGINT, record_stop_signal);
  previous_terminate = std::signal(SIGTERM, record_stop_signal);
}

StopSignalHandler::~StopSignalHandler() {
  std::signal(SIGINT, previous_interrupt);
  std::signal(SIGTERM, previous_terminate);
}

int StopSignalHandler::received() const { return stop_signal; }

}  // namespace tessera
