#include "components/locomotion/robot_track.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

namespace icosa::components::locomotion {

void RobotTrack::see(double time_s, const sim::geometry::Vec3& com_m) {
  if (!first_) first_ = Seen{time_s, com_m};
  last_ = Seen{time_s, com_m};
}

double RobotTrack::distance_m() const {
  if (!first_ || !last_) return 0.0;
  return std::hypot(last_->com_m.x - first_->com_m.x, last_->com_m.y - first_->com_m.y);
}

void RobotTrack::add_to(nlohmann::ordered_json& summary) const {
  if (!first_ || !last_) return;
  const sim::geometry::Vec3& a = first_->com_m;
  const sim::geometry::Vec3& b = last_->com_m;
  summary["start_time_s"] = first_->time_s;
  summary["end_time_s"] = last_->time_s;
  summary["start_com_m"] = {a.x, a.y, a.z};
  summary["end_com_m"] = {b.x, b.y, b.z};
  summary["distance_m"] = distance_m();
}

nlohmann::ordered_json locomotion_summary(std::uint32_t robot_id, const std::string& policy_file,
                                          long commands) {
  nlohmann::ordered_json summary;
  summary["robot_id"] = robot_id;
  summary["policy_file"] = policy_file;
  summary["commands"] = commands;
  return summary;
}

}  // namespace icosa::components::locomotion
