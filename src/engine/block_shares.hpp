// Which blocks of particles each thread takes in one phase of the stepping
// force evaluation: a run of consecutive blocks with an equal share of the
// time the phase spent on them last step (smoothed). Measured time, not
// entry counts: the bottom of a bed, with the floor and more contacts, costs
// more than its share of entries. Runs keep each thread on mostly the same
// particles step after step; moving blocks between threads (dynamic
// scheduling) costs more in cache traffic than it saves. Which thread does a
// block changes no result.
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

namespace finepack {

class BlockShares {
 public:
  // Called once per step, before the threads start.
  void prepare(std::size_t blocks) {
    if (seconds_.size() != blocks) seconds_.assign(blocks, 1.0);
    before_.resize(blocks + 1);
    before_[0] = 0.0;
    for (std::size_t b = 0; b < blocks; ++b) before_[b + 1] = before_[b] + seconds_[b];
  }

  // First block of thread t of `threads`; thread t ends where t + 1 starts.
  [[nodiscard]] std::size_t start(int t, int threads) const {
    const std::size_t blocks = seconds_.size();
    if (t >= threads) return blocks;  // the last run ends at the end, whatever the timings
    const double target = before_[blocks] * t / threads;
    return static_cast<std::size_t>(std::lower_bound(before_.begin(), before_.end() - 1, target) -
                                    before_.begin());
  }

  // Each block is written by the one thread that ran it.
  void record(std::size_t block, double seconds) {
    seconds_[block] = 0.5 * seconds_[block] + 0.5 * seconds;
  }

 private:
  std::vector<double> seconds_;  // per block
  std::vector<double> before_;   // prefix sums of seconds_
};

}  // namespace finepack
