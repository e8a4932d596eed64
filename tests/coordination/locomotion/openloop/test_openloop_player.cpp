// The one place open-loop targets come from: control instant k plays the signal at time
// k * control period, and sim times in nanoseconds map to instants without rounding.
#include "coordination/locomotion/openloop/openloop_player.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace icosa::coordination::locomotion::openloop {
namespace {

TEST(OpenLoopPlayer, InstantKPlaysTheSignalAtKControlPeriods) {
  // n = 5, t = 4 s: sub-intervals of 0.8 s, so instants 0-7 play y0, 8-15 y1, ...
  const PeriodicSignal signal{4.0, {0.7, 0.8, 0.9, 1.0, 1.1}, 0.0};
  const OpenLoopPlayer player({signal, signal}, 0.1);
  EXPECT_EQ(player.muscles(), 2u);
  for (long k = 0; k < 120; ++k) {
    const auto targets = player.targets_at(k);
    ASSERT_EQ(targets.size(), 2u);
    EXPECT_EQ(targets[0], signal.preferred_at(static_cast<double>(k) * 0.1)) << k;
  }
  // The boundaries fall on instants: instant 8 (0.8 s) is the second sub-interval.
  EXPECT_EQ(player.targets_at(7)[0], 0.7);
  EXPECT_EQ(player.targets_at(8)[0], 0.8);
  EXPECT_EQ(player.targets_at(39)[0], 1.1);
  EXPECT_EQ(player.targets_at(40)[0], 0.7) << "the next period";
}

TEST(OpenLoopPlayer, NanosecondsMapToInstantsExactly) {
  const OpenLoopPlayer player({PeriodicSignal{4.0, {1.0}, 0.0}}, 0.1);
  EXPECT_EQ(player.instant_at(0), 0);
  EXPECT_EQ(player.instant_at(99'999'999), 0);
  EXPECT_EQ(player.instant_at(100'000'000), 1);
  EXPECT_EQ(player.instant_at(800'000'000), 8);
  EXPECT_EQ(player.instant_at(59'999'999'999), 599);
  EXPECT_EQ(player.instant_at(-1), -1);
  // Every world time step_count * 1 ms that is an instant, as the clock topic rounds it.
  for (long step = 0; step <= 60000; step += 100) {
    const double t = static_cast<double>(step) * 0.001;
    EXPECT_EQ(player.instant_at(std::llround(t * 1e9)), step / 100) << step;
  }
}

TEST(OpenLoopPlayer, ANonPositiveControlPeriodIsRejected) {
  EXPECT_THROW(OpenLoopPlayer({}, 0.0), std::invalid_argument);
  EXPECT_THROW(OpenLoopPlayer({}, -0.1), std::invalid_argument);
}

}  // namespace
}  // namespace icosa::coordination::locomotion::openloop
