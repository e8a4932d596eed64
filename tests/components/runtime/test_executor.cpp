#include "components/runtime/executor.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <thread>
#include <vector>

#include "tests/support/test_support.hpp"

namespace icosa::components::runtime {
namespace {

using namespace std::chrono_literals;
using testing::wait_until;

TEST(Executor, RunsInlineOnTheCallingThreadWhenIdle) {
  Executor executor(std::make_shared<WallClock>(), "test");
  executor.set_enabled(true);
  std::thread::id ran_on;
  executor.dispatch([&] { ran_on = std::this_thread::get_id(); });
  EXPECT_EQ(ran_on, std::this_thread::get_id());
}

TEST(Executor, DropsWorkWhileDisabled) {
  Executor executor(std::make_shared<WallClock>(), "test");
  int runs = 0;
  executor.dispatch([&] { ++runs; });
  executor.post([&] { ++runs; });
  std::this_thread::sleep_for(50ms);
  EXPECT_EQ(runs, 0);
}

TEST(Executor, NeverRunsTwoCallbacksAtOnceAndKeepsOrder) {
  Executor executor(std::make_shared<WallClock>(), "test");
  executor.set_enabled(true);
  std::atomic<int> running{0};
  std::atomic<int> overlaps{0};
  std::vector<int> order;  // touched only inside callbacks
  constexpr int kPerThread = 2000;
  auto producer = [&](int base) {
    for (int i = 0; i < kPerThread; ++i) {
      executor.dispatch([&, value = base + i] {
        if (running.fetch_add(1) != 0) overlaps.fetch_add(1);
        order.push_back(value);
        running.fetch_sub(1);
      });
    }
  };
  std::thread a(producer, 0);
  std::thread b(producer, 100000);
  a.join();
  b.join();
  ASSERT_TRUE(wait_until([&] {
    int size = 0;
    executor.run_exclusive([&] { size = static_cast<int>(order.size()); });
    return size == 2 * kPerThread;
  }));
  EXPECT_EQ(overlaps.load(), 0);
  // Each producer's items stay in the order it dispatched them.
  int last_a = -1, last_b = -1;
  for (const int value : order) {
    int& last = value >= 100000 ? last_b : last_a;
    EXPECT_GT(value, last);
    last = value;
  }
}

TEST(Executor, ReentrantDispatchIsQueuedNotNested) {
  Executor executor(std::make_shared<WallClock>(), "test");
  executor.set_enabled(true);
  std::atomic<int> depth{0};
  std::atomic<int> max_depth{0};
  std::atomic<int> runs{0};
  std::function<void()> body = [&] {
    const int d = ++depth;
    max_depth = std::max(max_depth.load(), d);
    if (runs.fetch_add(1) < 3) executor.dispatch(body);  // like a self-delivered sample
    --depth;
  };
  executor.dispatch(body);
  ASSERT_TRUE(wait_until([&] { return runs.load() == 4; }));
  EXPECT_EQ(max_depth.load(), 1);
}

TEST(Executor, SimClockDrivesTimersExactly) {
  auto clock = std::make_shared<SimClock>();
  Executor executor(clock, "test");
  std::atomic<int> fired{0};
  executor.add_timer(from_seconds(0.1), [&] { fired.fetch_add(1); });
  executor.set_enabled(true);
  // 1 s of sim time in 10 ms steps: exactly 10 periods of 0.1 s.
  for (int step = 1; step <= 100; ++step) clock->set_time(from_seconds(step * 0.01));
  ASSERT_TRUE(wait_until([&] { return fired.load() == 10; }));
  // Wall time passing without sim time changes nothing.
  std::this_thread::sleep_for(200ms);
  EXPECT_EQ(fired.load(), 10);
  // A jump of 0.55 s fires each missed period once (5 more).
  clock->set_time(from_seconds(1.55));
  ASSERT_TRUE(wait_until([&] { return fired.load() == 15; }));
  std::this_thread::sleep_for(100ms);
  EXPECT_EQ(fired.load(), 15);
}

TEST(Executor, SimClockGoingBackRestartsTimers) {
  auto clock = std::make_shared<SimClock>();
  clock->set_time(from_seconds(10.0));
  Executor executor(clock, "test");
  std::atomic<int> fired{0};
  executor.add_timer(from_seconds(1.0), [&] { fired.fetch_add(1); });
  executor.set_enabled(true);
  clock->set_time(from_seconds(0.0));  // a world reset
  clock->set_time(from_seconds(0.5));
  std::this_thread::sleep_for(100ms);
  EXPECT_EQ(fired.load(), 0);  // not 10 catch-up fires, nor one per old period
  // Restarted one period after the reset was seen (at 0 or 0.5 s): one fire by 1.6 s.
  clock->set_time(from_seconds(1.6));
  ASSERT_TRUE(wait_until([&] { return fired.load() == 1; }));
  std::this_thread::sleep_for(100ms);
  EXPECT_EQ(fired.load(), 1);
}

TEST(Executor, WallTimerFiresRepeatedlyAndStopsWhenDisabled) {
  Executor executor(std::make_shared<WallClock>(), "test");
  std::atomic<int> fired{0};
  executor.add_timer(from_seconds(0.01), [&] { fired.fetch_add(1); });
  executor.set_enabled(true);
  ASSERT_TRUE(wait_until([&] { return fired.load() >= 5; }));
  executor.set_enabled(false);
  const int at_disable = fired.load();
  std::this_thread::sleep_for(100ms);
  EXPECT_EQ(fired.load(), at_disable);
}

TEST(Executor, ThrowingCallbackDoesNotStopTheExecutor) {
  Executor executor(std::make_shared<WallClock>(), "test");
  executor.set_enabled(true);
  int runs = 0;
  executor.dispatch([] { throw std::runtime_error("boom"); });
  executor.dispatch([&] { ++runs; });
  EXPECT_EQ(runs, 1);
}

}  // namespace
}  // namespace icosa::components::runtime
