#pragma once

#include <array>
#include <vector>

#include "sim/sensors/battery.hpp"
#include "sim/sensors/sensor_spec.hpp"
#include "sim/world/motor_work.hpp"
#include "sim/world/robot_reading.hpp"

// What a gait costs (issue 25): one robot's motor work, and the electrical energy its end caps
// draw, each end cap's integrated by its own Battery (end_cap_power_w: drive efficiency,
// holding loss, idle draw; the trapezoid rule over the readings).
namespace icosa::sim::sensors {

class EnergyMeter {
 public:
  EnergyMeter(const model::TensegrityModel& model, const BatterySpec& battery,
              double spool_radius_m = kSpoolRadius_m);

  void observe(const world::RobotReading& reading);
  // Mechanical: the motors' positive work (reeling in under tension), J.
  double motor_work_j() const { return motor_work_.joules(); }
  // Electrical: every end cap's draw, idle included, J.
  double electrical_j() const;
  // What all the end caps' batteries hold when full, J.
  double capacity_j() const;

 private:
  BatterySpec battery_;
  double spool_radius_m_;
  std::vector<std::array<int, 2>> carried_;
  std::vector<Battery> batteries_;  // one per end cap
  world::MotorWork motor_work_;
};

}  // namespace icosa::sim::sensors
