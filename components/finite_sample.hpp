#pragma once

// Samples from other programs are outside input (issue 22): one NaN or infinity that reaches a
// simulation, a planner or a controller spreads into everything it touches (a NaN motor target
// makes the whole Simbody world unstable, for every robot). Every component that takes numbers
// from DDS checks each sample here, at its edge, and drops one that is not finite throughout,
// counting it in a DroppedSamples, which says when to warn: at the first drop of each robot,
// not at every sample of a flood.

#include <cmath>
#include <cstdint>
#include <map>
#include <mutex>

#include "icosa/msg/all_types.h"

namespace icosa::components {

// Whether every double of a value is finite (not NaN, not +-infinity).
inline bool all_finite(double value) { return std::isfinite(value); }
inline bool all_finite(const msg::Vector3& v) {
  return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z());
}
inline bool all_finite(const msg::Quaternion& q) {
  return std::isfinite(q.w()) && std::isfinite(q.x()) && std::isfinite(q.y()) &&
         std::isfinite(q.z());
}

// Every element of an array or a sequence.
template <class Range>
bool all_finite_each(const Range& range) {
  for (const auto& element : range) {
    if (!all_finite(element)) return false;
  }
  return true;
}

inline bool all_finite(const msg::Pose& pose) {
  return all_finite(pose.position_m()) && all_finite(pose.orientation());
}
inline bool all_finite(const msg::Twist& twist) {
  return all_finite(twist.linear_m_s()) && all_finite(twist.angular_rad_s());
}
// Every target, masked or not: a command with a NaN anywhere is not a command to trust.
inline bool all_finite(const msg::MuscleCommand& command) {
  return all_finite_each(command.target_rest_lengths_m());
}
inline bool all_finite(const msg::MuscleState& muscles) {
  return all_finite_each(muscles.rest_lengths_m()) && all_finite_each(muscles.lengths_m()) &&
         all_finite_each(muscles.tensions_n());
}
inline bool all_finite(const msg::RobotState& state) {
  return all_finite(state.body_pose()) && all_finite(state.body_velocity()) &&
         all_finite_each(state.position_covariance()) &&
         all_finite_each(state.orientation_covariance());
}
inline bool all_finite(const msg::GroundTruth& state) {
  return all_finite(state.body_pose()) && all_finite(state.body_velocity()) &&
         all_finite_each(state.rod_end_positions_m()) &&
         all_finite_each(state.rod_end_contact_force_n());
}
// Every measured number of an end cap's sample (its stamp aside).
inline bool all_finite(const msg::EndCapSensors& s) {
  return all_finite(s.specific_force_m_s2()) && all_finite(s.angular_rate_rad_s()) &&
         all_finite(s.magnetic_field_ut()) && all_finite_each(s.tension_n()) &&
         all_finite_each(s.rest_length_m()) && all_finite_each(s.motor_torque_n_m());
}
inline bool all_finite(const msg::BeaconRanges& s) {
  for (const auto& range : s.ranges()) {
    if (!std::isfinite(range.range_m())) return false;
  }
  return true;
}
inline bool all_finite(const msg::Goal& goal) {
  return all_finite(goal.target_m()) && std::isfinite(goal.tolerance_m());
}
inline bool all_finite(const msg::Path& path) { return all_finite_each(path.waypoints_m()); }
inline bool all_finite(const msg::Poi& poi) {
  return all_finite(poi.position_m()) && std::isfinite(poi.value());
}

// The samples of one topic a component dropped, per robot. Safe to read from any thread.
class DroppedSamples {
 public:
  // Counts one dropped sample of `robot_id`; true when it is that robot's first (warn then).
  // Robots past the first kTrackedRobots are counted but never warned about: a writer that
  // cycles through every robot_id must not grow the map without bound.
  bool count(std::uint32_t robot_id) {
    std::lock_guard lock(mutex_);
    ++total_;
    const auto found = per_robot_.find(robot_id);
    if (found != per_robot_.end()) {
      ++found->second;
      return false;
    }
    if (per_robot_.size() >= kTrackedRobots) return false;
    per_robot_.emplace(robot_id, 1);
    return true;
  }
  long total() const {
    std::lock_guard lock(mutex_);
    return total_;
  }
  long of(std::uint32_t robot_id) const {
    std::lock_guard lock(mutex_);
    const auto found = per_robot_.find(robot_id);
    return found == per_robot_.end() ? 0 : found->second;
  }

  static constexpr std::size_t kTrackedRobots = 4096;

 private:
  mutable std::mutex mutex_;
  long total_ = 0;
  std::map<std::uint32_t, long> per_robot_;
};

}  // namespace icosa::components
