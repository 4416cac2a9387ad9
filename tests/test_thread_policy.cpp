// The thread count of a run and the warning when processes x threads
// exceed the machine's cores.
#include <gtest/gtest.h>

#include "run/thread_policy.hpp"

namespace finepack {
namespace {

TEST(ThreadPolicy, AutomaticIsOneThreadForSmallBedsAndAllCoresForLargeOnes) {
  CaseConfig c;
  EXPECT_EQ(run_threads(c, 0, 500, 8), 1);
  EXPECT_EQ(run_threads(c, 0, 50000, 8), 8);
  EXPECT_EQ(run_threads(c, 3, 500, 8), 3);
  c.run.threads = 2;
  EXPECT_EQ(run_threads(c, 0, 50000, 8), 2);
}

TEST(ThreadPolicy, WarnsOnlyWhenProcessesTimesThreadsExceedTheCores) {
  EXPECT_TRUE(oversubscription_warning(1, 2, 2).empty());
  EXPECT_TRUE(oversubscription_warning(2, 1, 2).empty());
  EXPECT_TRUE(oversubscription_warning(2, 4, 8).empty());
  const std::string three_by_two = oversubscription_warning(3, 2, 2);
  EXPECT_NE(three_by_two.find("3 processes x 2 threads"), std::string::npos) << three_by_two;
  EXPECT_NE(three_by_two.find("2 cores"), std::string::npos) << three_by_two;
  EXPECT_NE(three_by_two.find("oversubscribed"), std::string::npos) << three_by_two;
  const std::string threads = oversubscription_warning(1, 4, 2);
  EXPECT_NE(threads.find("--threads 2"), std::string::npos) << threads;
}

}  // namespace
}  // namespace finepack
