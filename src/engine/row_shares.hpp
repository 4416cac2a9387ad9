// Which rows (particles) each thread takes in the stepping force
// evaluation, for the pair phase and the closing pass alike: one run of
// consecutive rows per thread, its ends moved each step toward equal time
// from the time each thread took last step (both phases together).
//
// Measured time, not entry counts: the bottom of a bed (the floor, more
// contacts) and the rows beside another thread's run (their partners' data
// was written by the other core) cost more than their share of entries.
// Runs keep each thread on mostly the same particles step after step; moving
// rows between threads every step (dynamic scheduling) costs more in cache
// traffic than it saves. The ends move in steps of kGrain rows, so the cut
// can sit between any two blocks' worth of work, not only at block ends.
// Which thread does a row changes no result (every sum has one order), so
// the shares are free to follow the timings.
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

namespace finepack {

class RowShares {
 public:
  // Run ends are multiples of this: no cache line of a per-row array of
  // bytes, doubles or vectors is written by two threads.
  static constexpr std::size_t kGrain = 64;

  // Called once per step, before the threads start, with the thread count
  // the parallel region is expected to have. Moves the run ends toward equal
  // time using the cost per row each thread measured (smoothed over steps).
  void prepare(std::size_t rows, int threads) {
    const auto t_count = static_cast<std::size_t>(threads < 1 ? 1 : threads);
    if (end_.size() != t_count + 1 || rows_ == 0) {
      rows_ = rows;
      cost_per_row_.assign(t_count, 0.0);
      end_.assign(t_count + 1, 0);
      for (std::size_t t = 0; t <= t_count; ++t) end_[t] = even_end(t, t_count);
      return;
    }
    if (rows != rows_) {
      // Spheres came or went (an outlet, a pour): the runs scaled to the
      // new count, their costs kept, so that a discharge that changes the
      // count at every rebuild still balances by the timings.
      const double scale = static_cast<double>(rows) / static_cast<double>(rows_);
      rows_ = rows;
      for (std::size_t t = 1; t < t_count; ++t)
        end_[t] =
            std::clamp(round_to_grain(static_cast<double>(end_[t]) * scale), end_[t - 1], rows_);
      end_[t_count] = rows_;
    }
    for (std::size_t t = 0; t < t_count; ++t) {
      if (cost_per_row_[t] <= 0.0) return;  // a thread has no timing yet (or had no rows)
    }
    // Cumulative cost is piecewise linear over the current runs; put the
    // new ends at equal fractions of it.
    auto run_cost = [&](std::size_t t) {
      return cost_per_row_[t] * static_cast<double>(end_[t + 1] - end_[t]);
    };
    double total = 0.0;
    for (std::size_t t = 0; t < t_count; ++t) total += run_cost(t);
    std::vector<std::size_t>& next = scratch_;
    next.assign(t_count + 1, 0);
    next[t_count] = rows_;
    std::size_t run = 0;
    double before = 0.0;  // cost of the runs before `run`
    for (std::size_t t = 1; t < t_count; ++t) {
      const double target = total * static_cast<double>(t) / static_cast<double>(t_count);
      while (run + 1 < t_count && before + run_cost(run) < target) {
        before += run_cost(run);
        ++run;
      }
      const double row = static_cast<double>(end_[run]) + (target - before) / cost_per_row_[run];
      next[t] = std::clamp(round_to_grain(row), next[t - 1], rows_);
    }
    end_.swap(next);
  }

  // First row of thread t of `threads`; thread t ends where t + 1 starts.
  // With another thread count than prepare() was given, an even split.
  [[nodiscard]] std::size_t begin(int t, int threads) const {
    const auto tt = static_cast<std::size_t>(t), count = static_cast<std::size_t>(threads);
    if (count + 1 != end_.size()) return even_end(tt, count);
    return end_[std::min(tt, count)];
  }

  // Thread t's time for its run this step. Each thread writes its own entry.
  void record(int t, double seconds) {
    const auto tt = static_cast<std::size_t>(t);
    if (tt >= cost_per_row_.size()) return;
    const std::size_t rows = end_[tt + 1] - end_[tt];
    if (rows == 0) return;  // nothing measured: keep the last estimate
    const double measured = seconds / static_cast<double>(rows);
    cost_per_row_[tt] =
        cost_per_row_[tt] > 0.0 ? 0.5 * cost_per_row_[tt] + 0.5 * measured : measured;
  }

 private:
  [[nodiscard]] std::size_t even_end(std::size_t t, std::size_t threads) const {
    if (t >= threads) return rows_;
    return std::min(rows_, round_to_grain(static_cast<double>(rows_) * static_cast<double>(t) /
                                          static_cast<double>(threads)));
  }
  [[nodiscard]] static std::size_t round_to_grain(double row) {
    if (!(row > 0.0)) return 0;
    return static_cast<std::size_t>(row / kGrain + 0.5) * kGrain;
  }

  std::size_t rows_ = 0;
  std::vector<std::size_t> end_;      // per thread, its first row; then rows_
  std::vector<double> cost_per_row_;  // per thread, s per row (smoothed); 0: none yet
  std::vector<std::size_t> scratch_;
};

}  // namespace finepack
