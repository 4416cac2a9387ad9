// How the threads of the stepping force evaluation hand the pair phase's
// results on to the closing pass (force_pipeline.cpp), without a barrier.
//
// A thread's closing pass needs the terms that the threads before it left
// for its particles (their pairs' partners lie in later runs, never in
// earlier ones), so thread t waits only for threads 0 .. t - 1 to finish
// their pairs; thread 0 waits for nobody. With one cut for both phases the
// threads then only need equal totals (pairs plus closing), not equal
// times in each phase: thread 0, whose run holds the floor (a costlier
// closing pass per row), finishes its pairs first and goes straight on.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <thread>

namespace finepack {

class PairPhaseHandoff {
 public:
  // Before a parallel region of at most `threads` threads (not inside it).
  void begin_step(int threads) {
    const auto count = static_cast<std::size_t>(threads < 1 ? 1 : threads);
    if (count != count_) {
      flags_ = std::make_unique<Flag[]>(count);
      count_ = count;
      generation_ = 0;
    }
    ++generation_;
  }

  // Thread `thread` has finished its pairs (its seam terms are published).
  void done(int thread) {
    flags_[static_cast<std::size_t>(thread)].step.store(generation_, std::memory_order_release);
  }

  // Returns once threads 0 .. thread - 1 have finished their pairs.
  void wait_for_earlier(int thread) const {
    for (int t = 0; t < thread; ++t) {
      const std::atomic<std::uint64_t>& step = flags_[static_cast<std::size_t>(t)].step;
      // Spin briefly (the wait is usually a few microseconds), then give the
      // core away, in case there are more threads than cores.
      for (unsigned spins = 0; step.load(std::memory_order_acquire) < generation_; ++spins) {
        if (spins < kSpinsBeforeYield) {
          relax();
        } else {
          std::this_thread::yield();
        }
      }
    }
  }

 private:
  static constexpr unsigned kSpinsBeforeYield = 1u << 14;
  static void relax() {
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#endif
  }

  struct alignas(64) Flag {  // one cache line each: no line is written by two threads
    std::atomic<std::uint64_t> step{0};
  };
  std::unique_ptr<Flag[]> flags_;
  std::size_t count_ = 0;
  std::uint64_t generation_ = 0;  // this step's number; a flag equal to it is done
};

}  // namespace finepack
