// What a gait costs: the motors' positive work and the end caps' electrical draw, against a
// hand computation over two readings.
#include "sim/sensors/energy_meter.hpp"

#include <gtest/gtest.h>

#include "sim/model/tensegrity_model.hpp"

namespace icosa::sim::sensors {
namespace {

world::RobotReading reading_at(double time_s, std::size_t muscles, double power_w,
                               double tension_n) {
  world::RobotReading r;
  r.time_s = time_s;
  r.muscles.resize(muscles);
  r.muscles[0].motor_power_w = power_w;   // reeling in under tension: work
  r.muscles[1].motor_power_w = -power_w;  // paying out: braked, not recovered
  r.muscles[0].tension_n = tension_n;
  return r;
}

TEST(EnergyMeter, MotorWorkAndElectricalEnergyAreTheTrapezoidOfTheDraw) {
  const auto model = model::load_model_preset("superball");
  EnergyMeter meter(model, BatterySpec{});
  const std::size_t n = model.muscles.size();
  meter.observe(reading_at(0.0, n, 10.0, 100.0));
  meter.observe(reading_at(2.0, n, 20.0, 100.0));
  EXPECT_DOUBLE_EQ(meter.motor_work_j(), 0.5 * (10.0 + 20.0) * 2.0);
  // Twelve end caps idle at 2 W; the one carrying muscle 0 draws its work over the drive
  // efficiency (0.6) and holds 100 N on a 12 mm spool (0.4 W per (N m)^2). Muscle 0 is
  // carried by one end cap only.
  const double holding = 0.4 * (100.0 * 0.012) * (100.0 * 0.012);
  const double mean_w = 12 * 2.0 + 0.5 * (10.0 + 20.0) / 0.6 + holding;
  EXPECT_NEAR(meter.electrical_j(), mean_w * 2.0, 1e-9);
  EXPECT_DOUBLE_EQ(meter.capacity_j(), 12 * 70.0 * 3600.0);
}

}  // namespace
}  // namespace icosa::sim::sensors
