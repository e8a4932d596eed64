#include "components/sensing/headless/estimator_setup.hpp"

#include "sim/sensors/mounting.hpp"

namespace icosa::components::sensing::headless {

EstimatorSetup estimator_setup(const sim::model::TensegrityModel& model,
                               const sim::sensors::SensorSpec& sensors, double start_x_m,
                               double start_y_m, bool use_contact_switches, double gravity_m_s2) {
  EstimatorSetup setup{model, {}, {}, {}};
  for (std::size_t n = 0; n < model.nodes.size(); ++n) {
    setup.mountings.push_back(sim::sensors::imu_mounting(model, static_cast<int>(n)));
  }
  estimation::EstimatorConfig& config = setup.config;
  config.rate_hz = sensors.rate_hz;
  // A sample is due latency_s after it is measured, and the world hands it over at its next
  // measurement: up to one period more, and DDS's delivery on top.
  config.latency_s = sensors.latency_s + 1.0 / sensors.rate_hz + 0.005;
  config.use_contact_switches = use_contact_switches;
  config.gravity_m_s2 = gravity_m_s2;
  config.magnetic_field_ut = sensors.magnetic_field_ut;
  for (const auto& beacon : sensors.beacons) config.beacons.push_back({beacon});
  config.noise.range_m = sensors.beacon_range.noise.white_sigma;
  setup.initial.x_m = start_x_m;
  setup.initial.y_m = start_y_m;
  return setup;
}

}  // namespace icosa::components::sensing::headless
