#pragma once

#include <deque>

#include "coordination/locomotion/flop_roll/flop_roll_senses.hpp"

namespace icosa::components::sensing::headless {

// What a perfect state estimator could know: robot 0's exact state, read when the end caps
// sample (every 1 / rate_hz of sim time) and handed to the controller only once it would have
// arrived (latency_s later). Beside the truth (read at the control instant itself) it shows
// what the sensors' timing alone does to a gait; beside an estimate, what the estimator does.
class SampledTruthSenses final : public coordination::locomotion::flop_roll::FlopRollSenses {
 public:
  SampledTruthSenses(const sim::world::World& world, double rate_hz, double latency_s);

  void observe(const sim::world::World& world, long steps_done) override;
  coordination::locomotion::flop_roll::FlopRollSensing sense(
      const sim::world::ControlInstant& now) override;

 private:
  struct Sample {
    double time_s;
    coordination::locomotion::flop_roll::FlopRollSensing sensing;
  };
  long every_steps_ = 1;
  double latency_s_ = 0.0;
  std::deque<Sample> pending_;                                    // measured, not yet arrived
  coordination::locomotion::flop_roll::FlopRollSensing arrived_;  // the newest arrived
};

}  // namespace icosa::components::sensing::headless
