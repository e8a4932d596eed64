#pragma once

#include <array>
#include <vector>

#include "components/sensing/estimation/estimation_epoch.hpp"
#include "components/sensing/estimation/estimator_config.hpp"
#include "components/sensing/estimation/estimator_core.hpp"
#include "components/sensing/estimation/robot_estimate.hpp"
#include "sim/model/tensegrity_model.hpp"
#include "sim/sensors/end_cap_sample.hpp"

// A SUPERball's state from what its end caps measure (docs/estimation.md): each rod's
// orientation by a multiplicative EKF on its two IMUs, the body as the rigid fit of the shape
// that the rods' directions and the cables' lengths give, the base face from the contact
// switches or gravity, position by rolling odometry fused with beacon ranges, and the sensors'
// health.
// Deterministic: the same samples, added in the same order, with the same estimate_at calls,
// give the same estimates bit for bit (the arrival order within one measurement instant does
// not matter).
namespace icosa::components::sensing::estimation {

class StateEstimator {
 public:
  // `imu_mountings[n]`: end cap n's IMU frame in the model frame (w, x, y, z), as
  // sim::sensors::imu_mounting gives it.
  StateEstimator(const sim::model::TensegrityModel& model,
                 const std::vector<std::array<double, 4>>& imu_mountings,
                 const EstimatorConfig& config, const InitialPose& initial = {});

  void add(const sim::sensors::EndCapSample& sample);
  void add(const sim::sensors::BeaconRangeSample& sample);
  // Fuses everything measured up to time_s. Samples measured before time_s - latency_s are
  // committed: later arrivals from then are dropped (late_samples() counts them).
  RobotEstimate estimate_at(double time_s);

  long late_samples() const { return buffer_.dropped_late(); }

 private:
  EstimatorConfig config_;
  EpochBuffer buffer_;
  EstimatorCore core_;
};

}  // namespace icosa::components::sensing::estimation
