#pragma once

#include <array>
#include <cstdint>

#include "sim/geometry/icosahedron.hpp"

// What the state estimator outputs: plain values, one field per field of a DDS topic.
namespace icosa::components::sensing::estimation {

inline constexpr std::size_t kEndCaps = 12;

enum class SensorCondition : std::uint8_t { ok, dead, stuck, inconsistent };
enum class BaseFaceSource : std::uint8_t { none, contacts, gravity };

// One end cap's sensors (docs/estimation.md, "Health").
struct EndCapHealth {
  SensorCondition imu = SensorCondition::ok;
  SensorCondition contact = SensorCondition::ok;
  std::array<SensorCondition, 2> tension{SensorCondition::ok, SensorCondition::ok};
  double missing_fraction = 0.0;  // of the samples expected since the start
};

struct RobotEstimate {
  double time_s = 0.0;
  // The body (model frame) in the world, comparable with sim::world::best_fit_orientation;
  // the covariance (row-major) is of the small world-frame rotation error (rad^2).
  std::array<double, 4> orientation{1.0, 0.0, 0.0, 0.0};
  std::array<double, 9> orientation_covariance{};
  sim::geometry::Vec3 position_m;  // the centre of mass
  std::array<double, 9> position_covariance{};
  sim::geometry::Vec3 velocity_m_s;
  sim::geometry::Vec3 angular_velocity_rad_s;  // world frame
  int base_face = -1;                          // index into hull_faces; -1 unless settled on one
  BaseFaceSource base_face_source = BaseFaceSource::none;
  std::array<bool, kEndCaps> node_in_contact{};
  bool leaning = false;  // more than three end caps pressed
  std::array<EndCapHealth, kEndCaps> health{};
  std::uint32_t beacons_heard = 0;   // beacons ranged in the last second
  std::uint32_t silent_beacons = 0;  // bit b: configured beacon b not ranged in the last second
};

}  // namespace icosa::components::sensing::estimation
