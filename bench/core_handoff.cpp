// How long one core takes to see a value another core wrote: two threads,
// pinned to cores 0 and 1, pass a counter back and forth through one cache
// line. Each pass is one cache line moving between the cores, the price of
// every line that the two threads of a step share (the partners' state
// beside the cut, the seam terms, the handoff flags: docs/PERFORMANCE.md,
// "Two threads on the settled bed", has this machine's number). Where the
// two cores share no cache that a line could move through quickly, it
// takes as long as a load from memory.
//
// Run it on a quiet machine: where another program keeps a core busy, a
// pass also waits for the scheduler, several times as long.
//
//   build-bench/bench/finepack_core_handoff [passes]
#include <pthread.h>
#include <sched.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <thread>

namespace {

// Pins the calling thread to one core; false where the machine refuses.
bool pin_to_core(int core) {
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(core, &set);
  return pthread_setaffinity_np(pthread_self(), sizeof set, &set) == 0;
}

// The shared line. Thread `parity` moves the count from an even (0) or odd
// (1) value to the next one, so each pass waits for the other thread's.
alignas(64) std::atomic<long> counter{0};

void pass_back_and_forth(long passes, long parity) {
  for (long next = parity; next < passes; next += 2) {
    while (counter.load(std::memory_order_acquire) != next) {
    }
    counter.store(next + 1, std::memory_order_release);
  }
}

}  // namespace

int main(int argc, char** argv) {
  const long passes = argc > 1 ? std::atol(argv[1]) : 2'000'000;
  if (passes < 2) {
    std::fprintf(stderr, "usage: %s [passes >= 2]\n", argv[0]);
    return 2;
  }
  if (std::thread::hardware_concurrency() < 2) {
    std::fprintf(stderr, "needs two cores\n");
    return 1;
  }
  bool other_pinned = false;  // read after the join
  std::thread other([&] {
    other_pinned = pin_to_core(1);
    pass_back_and_forth(passes, 1);
  });
  const bool this_pinned = pin_to_core(0);
  const auto start = std::chrono::steady_clock::now();
  pass_back_and_forth(passes, 0);
  other.join();
  const double ns =
      std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - start).count();
  std::printf("one pass between cores 0 and 1: %.1f ns (%ld passes%s)\n",
              ns / static_cast<double>(passes), passes,
              this_pinned && other_pinned ? "" : ", threads not pinned");
  return 0;
}
