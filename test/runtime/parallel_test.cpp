// for_each_parallel: every job runs once, errors come back.

#include "runtime/parallel.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <vector>

using hemuro::runtime::for_each_parallel;

TEST(Parallel, EveryJobRunsExactlyOnce) {
  std::vector<std::atomic<int>> runs(100);
  for_each_parallel(runs.size(), 3, [&](std::size_t i) { ++runs[i]; });
  for (const auto& r : runs) EXPECT_EQ(r.load(), 1);
}

TEST(Parallel, TheFirstErrorIsRethrownAfterTheOthersEnded) {
  std::atomic<int> ended{0};
  EXPECT_THROW(for_each_parallel(10, 2,
                                 [&](std::size_t i) {
                                   ++ended;
                                   if (i == 3) throw std::runtime_error("job 3");
                                 }),
               std::runtime_error);
  EXPECT_EQ(ended.load(), 10);
}

TEST(Parallel, NoJobsIsNothing) {
  for_each_parallel(0, 4, [](std::size_t) { FAIL(); });
}
