#include "sim/sensors/energy_meter.hpp"

#include <algorithm>

#include "sim/sensors/mounting.hpp"

namespace icosa::sim::sensors {

EnergyMeter::EnergyMeter(const model::TensegrityModel& model, const BatterySpec& battery,
                         double spool_radius_m)
    : battery_(battery),
      spool_radius_m_(spool_radius_m),
      carried_(carried_cables(model)),
      batteries_(carried_.size(), Battery(battery)) {}

void EnergyMeter::observe(const world::RobotReading& reading) {
  double motor_w = 0.0;
  for (const world::MuscleReading& m : reading.muscles) motor_w += std::max(0.0, m.motor_power_w);
  if (started_) motor_work_j_ += 0.5 * (motor_w_ + motor_w) * (reading.time_s - time_s_);
  started_ = true;
  time_s_ = reading.time_s;
  motor_w_ = motor_w;
  for (std::size_t cap = 0; cap < carried_.size(); ++cap) {
    batteries_[cap].add(reading.time_s,
                        end_cap_power_w(battery_, spool_radius_m_, reading.muscles, carried_[cap]));
  }
}

double EnergyMeter::electrical_j() const {
  double sum = 0.0;
  for (const Battery& b : batteries_) sum += b.energy_used_j();
  return sum;
}

double EnergyMeter::capacity_j() const {
  return static_cast<double>(carried_.size()) * battery_.capacity_wh * 3600.0;
}

}  // namespace icosa::sim::sensors
