#include "sim/sensors/energy_meter.hpp"

#include <algorithm>

#include "sim/sensors/battery.hpp"
#include "sim/sensors/mounting.hpp"

namespace icosa::sim::sensors {

EnergyMeter::EnergyMeter(const model::TensegrityModel& model, const BatterySpec& battery,
                         double spool_radius_m)
    : battery_(battery), spool_radius_m_(spool_radius_m), carried_(carried_cables(model)) {}

void EnergyMeter::observe(const world::RobotReading& reading) {
  double motor_w = 0.0;
  for (const world::MuscleReading& m : reading.muscles) motor_w += std::max(0.0, m.motor_power_w);
  double electrical_w = 0.0;
  for (const auto& cables : carried_)
    electrical_w += end_cap_power_w(battery_, spool_radius_m_, reading.muscles, cables);
  if (started_) {
    const double dt = reading.time_s - time_s_;
    motor_work_j_ += 0.5 * (motor_w_ + motor_w) * dt;
    electrical_j_ += 0.5 * (electrical_w_ + electrical_w) * dt;
  }
  started_ = true;
  time_s_ = reading.time_s;
  motor_w_ = motor_w;
  electrical_w_ = electrical_w;
}

double EnergyMeter::capacity_j() const {
  return static_cast<double>(carried_.size()) * battery_.capacity_wh * 3600.0;
}

}  // namespace icosa::sim::sensors
