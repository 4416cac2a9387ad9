// SIGINT and SIGTERM as a request to stop: a run checkpoints and stops at
// the end of its current stretch of steps instead of dying mid-write.
#pragma once

#include <csignal>
#include <mutex>

namespace finepack {

// Installs the handlers while at least one run is active (a study may run
// several at once): the first installs them, the last restores the old ones.
class StopSignals {
 public:
  StopSignals();
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

  // Whether a signal has arrived since the first guard was installed.
  [[nodiscard]] static bool requested();

 private:
  static inline std::mutex mutex_;
  static inline int active_ = 0;
  static inline void (*old_int_)(int) = SIG_DFL;
  static inline void (*old_term_)(int) = SIG_DFL;
};

}  // namespace finepack
