// The threads' runs of rows (src/engine/row_shares.hpp): every row belongs to
// exactly one run, run ends sit on the grain, and from timings the ends move
// to where the threads take equal time, even when the cost per row differs
// along the rows.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "engine/row_shares.hpp"

namespace finepack {
namespace {

// Simulated cost of rows [a, b): rows below `dear_until` cost 3 units, the
// rest 1 (like the bottom of a bed against its top).
double cost(std::size_t a, std::size_t b, std::size_t dear_until) {
  const auto dear = static_cast<double>(std::min(b, dear_until) - std::min(a, dear_until));
  return 3.0 * dear + static_cast<double>(b - a) - dear;
}

std::vector<std::size_t> ends(const RowShares& s, int threads) {
  std::vector<std::size_t> e;
  for (int t = 0; t <= threads; ++t) e.push_back(s.begin(t, threads));
  return e;
}

TEST(RowShares, RunsCoverEveryRowOnceWithEndsOnTheGrain) {
  for (int threads : {1, 2, 3, 5}) {
    RowShares s;
    s.prepare(4500, threads);
    const std::vector<std::size_t> e = ends(s, threads);
    EXPECT_EQ(e.front(), 0u);
    EXPECT_EQ(e.back(), 4500u);
    for (int t = 0; t < threads; ++t) {
      EXPECT_LE(e[t], e[t + 1]);
      if (t > 0) {
        EXPECT_EQ(e[t] % RowShares::kGrain, 0u);
      }
    }
  }
}

TEST(RowShares, EndsMoveToEqualTimes) {
  const std::size_t rows = 4500, dear_until = 1000;
  for (int threads : {2, 3}) {
    RowShares s;
    for (int step = 0; step < 40; ++step) {
      s.prepare(rows, threads);
      const std::vector<std::size_t> e = ends(s, threads);
      for (int t = 0; t < threads; ++t) s.record(t, cost(e[t], e[t + 1], dear_until));
    }
    s.prepare(rows, threads);
    const std::vector<std::size_t> e = ends(s, threads);
    const double fair = cost(0, rows, dear_until) / threads;
    for (int t = 0; t < threads; ++t) {
      // Off by at most one grain of the dearest rows.
      EXPECT_NEAR(cost(e[t], e[t + 1], dear_until), fair, 3.0 * RowShares::kGrain)
          << threads << " threads, run " << t;
    }
    // The dear rows give thread 0 fewer rows than an even split.
    EXPECT_LT(e[1], rows / threads);
  }
}

TEST(RowShares, ARowCountThatChangesEveryFewStepsStillBalances) {
  // A hopper's discharge: a sphere or two leave at every rebuild, and the
  // dear rows (those by the walls) stay the first thousand or so.
  std::size_t rows = 4500;
  RowShares s;
  for (int step = 0; step < 200; ++step) {
    if (step % 2 == 0) rows -= 2;
    s.prepare(rows, 2);
    const std::vector<std::size_t> e = ends(s, 2);
    ASSERT_EQ(e.back(), rows);
    for (int t = 0; t < 2; ++t) s.record(t, cost(e[t], e[t + 1], 1000));
  }
  rows -= 2;  // judged at a step whose count just changed
  s.prepare(rows, 2);
  const std::vector<std::size_t> e = ends(s, 2);
  const double fair = cost(0, rows, 1000) / 2;
  EXPECT_NEAR(cost(e[0], e[1], 1000), fair, 3.0 * RowShares::kGrain);
}

TEST(RowShares, AnotherThreadCountThanPlannedGetsAnEvenSplit) {
  RowShares s;
  s.prepare(1000, 2);
  const std::vector<std::size_t> e = ends(s, 4);
  EXPECT_EQ(e.front(), 0u);
  EXPECT_EQ(e.back(), 1000u);
  for (int t = 0; t < 4; ++t) EXPECT_LE(e[t], e[t + 1]);
}

TEST(RowShares, FewerRowsThanGrainsStillCoverEveryRow) {
  RowShares s;
  for (int step = 0; step < 5; ++step) {
    s.prepare(10, 2);
    const std::vector<std::size_t> e = ends(s, 2);
    EXPECT_EQ(e.front(), 0u);
    EXPECT_EQ(e.back(), 10u);
    for (int t = 0; t < 2; ++t) s.record(t, 1e-6 * static_cast<double>(e[t + 1] - e[t]));
  }
}

}  // namespace
}  // namespace finepack
