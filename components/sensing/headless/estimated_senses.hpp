#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "components/sensing/estimation/state_estimator.hpp"
#include "components/sensing/headless/estimation_accuracy.hpp"
#include "coordination/locomotion/flop_roll/flop_roll_senses.hpp"
#include "sim/sensors/robot_sensors.hpp"

namespace icosa::components::sensing::headless {

// A headless flop-and-roll player's senses on what a real robot can know: robot 0's end caps
// measured by the sensor models (sim/sensors) every 1 / rate_hz of sim time and fed to a
// state estimator, whose estimate the controller reads. It records the estimate beside the
// truth every accuracy_period_s (EstimationAccuracy).
class EstimatedSenses final : public coordination::locomotion::flop_roll::FlopRollSenses {
 public:
  // `measured`: what the world's sensors do; `expected`: what the estimator is told of them
  // (their rate, latency, the field, the beacons).
  EstimatedSenses(const sim::world::World& world, const sim::sensors::SensorSpec& measured,
                  const sim::sensors::SensorSpec& expected, std::uint64_t seed,
                  bool use_contact_switches, double accuracy_period_s = 0.1);

  void observe(const sim::world::World& world, long steps_done) override;
  coordination::locomotion::flop_roll::FlopRollSensing sense(
      const sim::world::ControlInstant& now) override;

  const std::vector<AccuracySample>& samples() const { return samples_; }
  EstimationAccuracy accuracy() const { return accuracy_of(samples_); }

 private:
  void record(const sim::world::World& world);

  sim::sensors::RobotSensors sensors_;
  estimation::StateEstimator estimator_;
  long every_steps_ = 1, accuracy_every_steps_ = 1;
  bool heard_ = false;  // a sample has reached the estimator
  std::vector<AccuracySample> samples_;
  // The truth so far: its last centre, the face it rests on and since when.
  std::optional<sim::geometry::Vec3> last_true_m_;
  double rolled_m_ = 0.0;
  int face_ = -1;
  double face_since_s_ = 0.0;
};

}  // namespace icosa::components::sensing::headless
