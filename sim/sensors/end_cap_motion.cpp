#include "sim/sensors/end_cap_motion.hpp"

#include <stdexcept>
#include <string>

#include "sim/geometry/vec3_math.hpp"
#include "sim/sensors/mounting.hpp"
#include "sim/world/rod_frame.hpp"

namespace icosa::sim::sensors {

std::array<double, 4> compose(const std::array<double, 4>& a, const std::array<double, 4>& b) {
  return {a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
          a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
          a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
          a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0]};
}

std::array<double, 4> inverse(const std::array<double, 4>& q) {
  return {q[0], -q[1], -q[2], -q[3]};
}

EndCapMount end_cap_mount(const model::TensegrityModel& model, int node) {
  for (std::size_t k = 0; k < model.rods.size(); ++k) {
    const model::RodSpec& rod = model.rods[k];
    if (rod.node_a != node && rod.node_b != node) continue;
    const std::array<double, 4> rod_in_model = world::rod_frame_in_model(model, k);
    const geometry::Vec3 centre = 0.5 * (model.nodes.at(rod.node_a) + model.nodes.at(rod.node_b));
    EndCapMount mount;
    mount.node = node;
    mount.rod = k;
    mount.station_m = geometry::unrotate(rod_in_model, model.nodes.at(node) - centre);
    mount.sensor_in_rod = compose(inverse(rod_in_model), imu_mounting(model, node));
    return mount;
  }
  throw std::invalid_argument("node " + std::to_string(node) + " is the end of no rod");
}

EndCapMotion end_cap_motion(const EndCapMount& mount, const world::RodState& rod) {
  const geometry::Vec3 arm = geometry::rotate(rod.orientation, mount.station_m);
  return {rod.position_m + arm, rod.velocity_m_s + geometry::cross(rod.angular_velocity_rad_s, arm),
          compose(rod.orientation, mount.sensor_in_rod), rod.angular_velocity_rad_s};
}

ImuReading ideal_imu(const EndCapMotion& motion, const geometry::Vec3& acceleration_m_s2,
                     const geometry::Vec3& gravity_m_s2, const geometry::Vec3& field_ut) {
  const auto& q = motion.sensor_in_ground;
  return {geometry::unrotate(q, acceleration_m_s2 - gravity_m_s2),
          geometry::unrotate(q, motion.angular_velocity_rad_s), geometry::unrotate(q, field_ut)};
}

}  // namespace icosa::sim::sensors
