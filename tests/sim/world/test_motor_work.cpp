// The motors' positive work: their reeling-in power over the muscles, by the trapezoid rule.
#include "sim/world/motor_work.hpp"

#include <gtest/gtest.h>

namespace icosa::sim::world {
namespace {

RobotReading with_power(double time_s, std::initializer_list<double> watts) {
  RobotReading r;
  r.time_s = time_s;
  for (const double w : watts) r.muscles.push_back(MuscleReading{.motor_power_w = w});
  return r;
}

TEST(MotorWork, PositivePowerIntegratedByTheTrapezoidRule) {
  MotorWork work;
  work.observe(with_power(0.0, {10.0, -4.0}));  // a muscle paid out: no work
  EXPECT_EQ(work.joules(), 0.0) << "one reading is no interval";
  work.observe(with_power(0.5, {30.0, 2.0}));
  EXPECT_DOUBLE_EQ(work.joules(), 0.5 * (10.0 + 32.0) * 0.5);
  work.observe(with_power(1.5, {-1.0, 0.0}));
  EXPECT_DOUBLE_EQ(work.joules(), 0.5 * (10.0 + 32.0) * 0.5 + 0.5 * 32.0 * 1.0);
}

}  // namespace
}  // namespace icosa::sim::world
