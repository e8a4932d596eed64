#pragma once

#include <array>
#include <vector>

#include "sim/sensors/end_cap_sample.hpp"
#include "sim/sensors/sensor_spec.hpp"
#include "sim/world/robot_reading.hpp"

namespace icosa::sim::sensors {

// One end cap's electrical draw now (W): for each cable it carries, max(0, motor power) over
// the drive efficiency (a motor is not a generator here: paying out under tension is braked,
// not recovered) plus the copper loss of the torque it holds, then the idle draw.
double end_cap_power_w(const BatterySpec& battery, double spool_radius_m,
                       const std::vector<world::MuscleReading>& muscles,
                       const std::array<int, 2>& cables);

// One end cap's energy, integrated by the trapezoid rule over the measure() calls, and its
// reports: mean power over each report period.
class Battery {
 public:
  explicit Battery(const BatterySpec& spec) : spec_(spec) {}
  // The draw at `time_s` (the first call starts the clock).
  void add(double time_s, double power_w);
  double energy_used_j() const { return energy_j_; }
  double state_of_charge() const;
  // The report at the last add()'s time, starting the next report period.
  BatterySample report(std::uint32_t end_cap);

 private:
  BatterySpec spec_;
  bool started_ = false;
  double time_s_ = 0.0;
  double power_w_ = 0.0;
  double energy_j_ = 0.0;
  double report_time_s_ = 0.0;
  double report_energy_j_ = 0.0;
};

}  // namespace icosa::sim::sensors
