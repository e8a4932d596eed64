#pragma once

#include <array>
#include <cstddef>

#include "sim/geometry/icosahedron.hpp"
#include "sim/model/tensegrity_model.hpp"
#include "sim/sensors/end_cap_sample.hpp"
#include "sim/world/world_state.hpp"

// Where an end cap's IMU is and how it moves: the rigid kinematics of a point and a frame fixed
// to its rod.
namespace icosa::sim::sensors {

// An end cap fixed to its rod: which rod, where on it (in the rod's frame) and the IMU frame
// in the rod's frame.
struct EndCapMount {
  int node = 0;
  std::size_t rod = 0;
  geometry::Vec3 station_m;               // the node in the rod frame
  std::array<double, 4> sensor_in_rod{};  // R_rod_sensor = R_model_rod^T * imu_mounting
};
EndCapMount end_cap_mount(const model::TensegrityModel& model, int node);

// The end cap in Ground now.
struct EndCapMotion {
  geometry::Vec3 position_m;
  geometry::Vec3 velocity_m_s;               // of the mounting point
  std::array<double, 4> sensor_in_ground{};  // R_ground_rod * R_rod_sensor
  geometry::Vec3 angular_velocity_rad_s;     // the rod's, in Ground
};
EndCapMotion end_cap_motion(const EndCapMount& mount, const world::RodState& rod);

// What a perfect IMU reads: specific force (acceleration minus gravity), the rod's angular
// rate and the field, all in the sensor frame. gravity_m_s2 is the world's gravity vector.
ImuReading ideal_imu(const EndCapMotion& motion, const geometry::Vec3& acceleration_m_s2,
                     const geometry::Vec3& gravity_m_s2, const geometry::Vec3& field_ut);

// The quaternion product a b (w, x, y, z): turn by b, then by a.
std::array<double, 4> compose(const std::array<double, 4>& a, const std::array<double, 4>& b);
std::array<double, 4> inverse(const std::array<double, 4>& q);

}  // namespace icosa::sim::sensors
