#include "sim/sensors/battery.hpp"

#include <algorithm>

namespace icosa::sim::sensors {

double end_cap_power_w(const BatterySpec& battery, double spool_radius_m,
                       const std::vector<world::MuscleReading>& muscles,
                       const std::array<int, 2>& cables) {
  double power = battery.idle_w;
  for (const int m : cables) {
    const world::MuscleReading& muscle = muscles.at(static_cast<std::size_t>(m));
    const double torque = muscle.tension_n * spool_radius_m;
    power += std::max(0.0, muscle.motor_power_w) / battery.drive_efficiency +
             battery.holding_loss_w_per_n_m2 * torque * torque;
  }
  return power;
}

void Battery::add(double time_s, double power_w) {
  if (started_) energy_j_ += 0.5 * (power_w_ + power_w) * (time_s - time_s_);
  if (!started_) report_time_s_ = time_s;
  started_ = true;
  time_s_ = time_s;
  power_w_ = power_w;
}

double Battery::state_of_charge() const {
  return std::max(0.0, 1.0 - energy_j_ / (spec_.capacity_wh * 3600.0));
}

BatterySample Battery::report(std::uint32_t end_cap) {
  const double period = time_s_ - report_time_s_;
  BatterySample sample{end_cap, time_s_, state_of_charge(), energy_j_,
                       period > 0.0 ? (energy_j_ - report_energy_j_) / period : power_w_};
  report_time_s_ = time_s_;
  report_energy_j_ = energy_j_;
  return sample;
}

}  // namespace icosa::sim::sensors
