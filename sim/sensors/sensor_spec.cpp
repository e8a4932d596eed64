#include "sim/sensors/sensor_spec.hpp"

namespace icosa::sim::sensors {

SensorSpec ideal_sensor_spec() {
  SensorSpec spec;
  spec.latency_s = 0.0;
  spec.drop_probability = 0.0;
  for (ChannelNoise* noise :
       {&spec.accelerometer, &spec.gyroscope, &spec.magnetometer, &spec.tension, &spec.encoder,
        &spec.torque, &spec.beacon_range.noise}) {
    *noise = ChannelNoise{};
  }
  return spec;
}

}  // namespace icosa::sim::sensors
