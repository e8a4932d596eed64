#include "coordination/experiments/parallel_for.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <vector>

namespace icosa::coordination::experiments {
namespace {

TEST(WorkerCount, OnePerJobAtMostAndAtLeastOne) {
  EXPECT_EQ(worker_count(4, 2), 2);
  EXPECT_EQ(worker_count(4, 10), 4);
  EXPECT_EQ(worker_count(3, 0), 1);
  EXPECT_GE(worker_count(0, 1000), 1);  // all cores
}

TEST(ParallelFor, RunsEveryJobOnce) {
  std::vector<std::atomic<int>> runs(100);
  EXPECT_EQ(parallel_for(runs.size(), 3, [&](std::size_t i) { ++runs[i]; }), 100u);
  for (const auto& r : runs) EXPECT_EQ(r.load(), 1);
}

TEST(ParallelFor, StartsNoJobOnceStopped) {
  std::atomic<int> started{0};
  const std::size_t done = parallel_for(
      50, 1, [&](std::size_t) { ++started; }, [&] { return started.load() >= 5; });
  EXPECT_EQ(done, 5u);
}

TEST(ParallelFor, RethrowsTheFailureAfterTheOthersFinish) {
  EXPECT_THROW(parallel_for(10, 2,
                            [](std::size_t i) {
                              if (i == 3) throw std::runtime_error("three");
                            }),
               std::runtime_error);
  JobFailure failure;
  parallel_for(
      10, 1,
      [](std::size_t i) {
        if (i == 3) throw std::runtime_error("three");
      },
      {}, &failure);
  EXPECT_EQ(failure.index, 3u);
  EXPECT_TRUE(failure.error);
}

}  // namespace
}  // namespace icosa::coordination::experiments
