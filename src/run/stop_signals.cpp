#include "run/stop_signals.hpp"

namespace finepack {
namespace {

volatile std::sig_atomic_t g_stop_signal = 0;
extern "C" void on_stop_signal(int sig) { g_stop_signal = sig; }

}  // namespace

StopSignals::StopSignals() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (active_++ == 0) {
    g_stop_signal = 0;
    old_int_ = std::signal(SIGINT, on_stop_signal);
    old_term_ = std::signal(SIGTERM, on_stop_signal);
  }
}

StopSignals::~StopSignals() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (--active_ == 0) {
    std::signal(SIGINT, old_int_);
    std::signal(SIGTERM, old_term_);
  }
}

bool StopSignals::requested() { return g_stop_signal != 0; }

}  // namespace finepack
