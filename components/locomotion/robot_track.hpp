#pragma once

#include <cstdint>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>

#include "sim/geometry/icosahedron.hpp"

namespace icosa::components::locomotion {

// What a locomotion component saw of its robot on robot_state, for its summary: the first
// and the last state's sim time and centre of mass.
class RobotTrack {
 public:
  struct Seen {
    double time_s = 0.0;
    sim::geometry::Vec3 com_m;
  };

  // The first call sets the start; every call sets the end.
  void see(double time_s, const sim::geometry::Vec3& com_m);
  const std::optional<Seen>& first() const { return first_; }
  const std::optional<Seen>& last() const { return last_; }
  // Horizontal distance from the first to the last centre of mass (0 before any state).
  double distance_m() const;
  // Once a state was seen: start_time_s, end_time_s, start_com_m, end_com_m, distance_m.
  void add_to(nlohmann::ordered_json& summary) const;

 private:
  std::optional<Seen> first_, last_;
};

// How every locomotion summary starts: robot_id, policy_file, commands.
nlohmann::ordered_json locomotion_summary(std::uint32_t robot_id, const std::string& policy_file,
                                          long commands);

}  // namespace icosa::components::locomotion
