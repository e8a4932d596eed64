#pragma once

#include "sim/world/robot_reading.hpp"

namespace icosa::sim::world {

// The motors' positive work, J: their power (tension times reel-in speed, reeling in only)
// summed over the muscles and integrated by the trapezoid rule over the readings it is shown.
// What a gait costs mechanically: the trials' energy meter and the energy-aware learner.
class MotorWork {
 public:
  void observe(const RobotReading& reading);
  double joules() const { return work_j_; }

 private:
  bool started_ = false;
  double time_s_ = 0.0, power_w_ = 0.0, work_j_ = 0.0;
};

}  // namespace icosa::sim::world
