#pragma once

#include <array>
#include <vector>

#include "components/sensing/estimation/estimator_config.hpp"
#include "sim/model/tensegrity_model.hpp"
#include "sim/sensors/sensor_spec.hpp"

namespace icosa::components::sensing::headless {

// What one robot's estimator knows before its first sample: the robot's model, where its
// IMUs sit on it, the sensors' settings (a world file's `sensors:`: rate, latency, the
// magnetic field, the beacons) and where it starts (its orientation comes from the sensors).
struct EstimatorSetup {
  sim::model::TensegrityModel model;
  std::vector<std::array<double, 4>> mountings;
  estimation::EstimatorConfig config;
  estimation::InitialPose initial;
};

// `use_contact_switches` false: the base face and contacts from gravity (IMUs) alone.
EstimatorSetup estimator_setup(const sim::model::TensegrityModel& model,
                               const sim::sensors::SensorSpec& sensors, double start_x_m,
                               double start_y_m, bool use_contact_switches, double gravity_m_s2);

}  // namespace icosa::components::sensing::headless
