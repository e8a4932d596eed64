#include "sim/sensors/energy_meter.hpp"

#include "sim/sensors/mounting.hpp"

namespace icosa::sim::sensors {

EnergyMeter::EnergyMeter(const model::TensegrityModel& model, const BatterySpec& battery,
                         double spool_radius_m)
    : battery_(battery),
      spool_radius_m_(spool_radius_m),
      carried_(carried_cables(model)),
      batteries_(carried_.size(), Battery(battery)) {}

void EnergyMeter::observe(const world::RobotReading& reading) {
  motor_work_.observe(reading);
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
