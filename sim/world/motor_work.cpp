#include "sim/world/motor_work.hpp"

#include <algorithm>

namespace icosa::sim::world {

void MotorWork::observe(const RobotReading& reading) {
  double power_w = 0.0;
  for (const MuscleReading& m : reading.muscles) power_w += std::max(0.0, m.motor_power_w);
  if (started_) work_j_ += 0.5 * (power_w_ + power_w) * (reading.time_s - time_s_);
  started_ = true;
  time_s_ = reading.time_s;
  power_w_ = power_w;
}

}  // namespace icosa::sim::world
