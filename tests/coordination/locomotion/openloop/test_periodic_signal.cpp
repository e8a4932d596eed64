// The open-loop signal of dissertation 4.1.
#include "coordination/locomotion/openloop/periodic_signal.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace icosa::coordination::locomotion::openloop {
namespace {

const PeriodicSignal kFive{4.0, {0.7, 0.9, 1.1, 0.8, 1.0}, 0.0};

TEST(PeriodicSignal, EachSubIntervalHoldsItsPreferredLength) {
  // n = 5 over t = 4 s: 0.8 s each.
  EXPECT_EQ(kFive.preferred_at(0.0), 0.7);
  EXPECT_EQ(kFive.preferred_at(0.79), 0.7);
  EXPECT_EQ(kFive.preferred_at(0.81), 0.9);
  EXPECT_EQ(kFive.preferred_at(2.0), 1.1);
  EXPECT_EQ(kFive.preferred_at(3.99), 1.0);
  EXPECT_EQ(kFive.interval_at(3.2 + 1e-9), 4u);
}

TEST(PeriodicSignal, RepeatsEveryPeriod) {
  for (double t = 0.05; t < 4.0; t += 0.1) {
    EXPECT_EQ(kFive.preferred_at(t), kFive.preferred_at(t + 4.0)) << t;
    EXPECT_EQ(kFive.preferred_at(t), kFive.preferred_at(t + 40.0)) << t;
  }
}

TEST(PeriodicSignal, APhaseShiftsItInTime) {
  PeriodicSignal shifted = kFive;
  shifted.phase_s = 0.8;  // one sub-interval ahead
  for (double t = 0.05; t < 8.0; t += 0.1) {
    EXPECT_EQ(shifted.preferred_at(t), kFive.preferred_at(t + 0.8)) << t;
  }
  shifted.phase_s = -0.8;
  EXPECT_EQ(shifted.preferred_at(0.1), 1.0) << "negative phases wrap";
}

TEST(PeriodicSignal, TheMotorSlewsTowardEachPreferredLengthAtItsSpeed) {
  // From 0.9 m at 0.2 m/s: 0.7 is reached after 1 s (still in sub-interval 1 until 0.8 s, so
  // it gets to 0.9 - 0.16 = 0.74, then turns toward 0.9).
  const auto rest = slewed_rest_lengths(kFive, 0.9, 0.2, 0.001, 4.0);
  EXPECT_NEAR(rest[800], 0.9 - 0.2 * 0.8, 1e-9);
  EXPECT_NEAR(rest[1600], 0.74 + 0.16, 1e-9) << "back up to 0.9 by the end of interval 2";
  for (std::size_t i = 1; i < rest.size(); ++i) {
    ASSERT_LE(std::abs(rest[i] - rest[i - 1]), 0.2 * 0.001 + 1e-12) << "never faster than z";
  }
}

TEST(PeriodicSignal, LengthsOutsideTheMotorsRangeAreRejected) {
  EXPECT_NO_THROW(validate(kFive, 0.7, 1.1));
  PeriodicSignal bad = kFive;
  bad.preferred_m[2] = 1.2;
  try {
    validate(bad, 0.7, 1.1);
    FAIL() << "1.2 m accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("preferred length 2"), std::string::npos) << e.what();
  }
  EXPECT_THROW(validate(PeriodicSignal{0.0, {0.8}, 0.0}, 0.7, 1.1), std::invalid_argument);
  EXPECT_THROW(validate(PeriodicSignal{4.0, {}, 0.0}, 0.7, 1.1), std::invalid_argument);
}

}  // namespace
}  // namespace icosa::coordination::locomotion::openloop
