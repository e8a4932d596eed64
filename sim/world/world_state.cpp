#include "sim/world/world_state.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace icosa::sim::world {
namespace {

// Vec3, FrictionAnchor and ScheduledImpulse are plain structs without
// comparisons of their own (elsewhere nothing compares them).
bool same(const geometry::Vec3& a, const geometry::Vec3& b) {
  return a.x == b.x && a.y == b.y && a.z == b.z;
}

bool same(const FrictionAnchor& a, const FrictionAnchor& b) {
  return a.active == b.active && a.slipping == b.slipping && same(a.world, b.world);
}

bool same(const ScheduledImpulse& a, const ScheduledImpulse& b) {
  return a.robot == b.robot && a.time_s == b.time_s && same(a.impulse_n_s, b.impulse_n_s);
}

template <class T>
bool same(const std::vector<T>& a, const std::vector<T>& b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(),
                    [](const T& x, const T& y) { return same(x, y); });
}

void require(bool fits, const std::string& what) {
  if (!fits) throw std::invalid_argument("world state does not fit the world: " + what);
}

std::string count_mismatch(const std::string& what, std::size_t in_state, std::size_t in_world) {
  return what + ": " + std::to_string(in_state) + " in the state, " + std::to_string(in_world) +
         " in the world";
}

void check_robot_fits(std::size_t r, const RobotState& robot, const model::TensegrityModel& model) {
  const std::string name = "robot " + std::to_string(r) + " ";
  require(robot.rods.size() == model.rods.size(),
          count_mismatch(name + "rods", robot.rods.size(), model.rods.size()));
  const std::size_t muscles = model.muscles.size();
  for (const auto& [what, size] :
       {std::pair{"muscles (rest lengths)", robot.rest_lengths_m.size()},
        std::pair{"muscles (targets)", robot.targets_m.size()},
        std::pair{"muscles (enabled flags)", robot.muscle_enabled.size()},
        std::pair{"muscles (reel speeds)", robot.reel_speed_m_s.size()},
        std::pair{"muscles (motor noise)", robot.motor_noise.size()}}) {
    require(size == muscles, count_mismatch(name + what, size, muscles));
  }
  const std::size_t slots = model.nodes.size() + model.rods.size();
  require(robot.friction_anchors.size() == slots,
          count_mismatch(name + "contact slots (friction anchors)", robot.friction_anchors.size(),
                         slots));
  require(robot.anchor_stations_m.size() == slots,
          count_mismatch(name + "contact slots (anchor stations)", robot.anchor_stations_m.size(),
                         slots));
  require(
      robot.robot_pushes.size() == model.rods.size(),
      count_mismatch(name + "rods (robot pushes)", robot.robot_pushes.size(), model.rods.size()));
}

}  // namespace

bool RodState::operator==(const RodState& o) const {
  return orientation == o.orientation && same(position_m, o.position_m) &&
         same(angular_velocity_rad_s, o.angular_velocity_rad_s) &&
         same(velocity_m_s, o.velocity_m_s);
}

bool RodPush::operator==(const RodPush& o) const {
  return same(torque_n_m, o.torque_n_m) && same(force_n, o.force_n);
}

bool RobotState::operator==(const RobotState& o) const {
  return rods == o.rods && rest_lengths_m == o.rest_lengths_m && targets_m == o.targets_m &&
         muscle_enabled == o.muscle_enabled && reel_speed_m_s == o.reel_speed_m_s &&
         motor_noise == o.motor_noise && infeasible == o.infeasible &&
         same(friction_anchors, o.friction_anchors) &&
         same(anchor_stations_m, o.anchor_stations_m) && robot_pushes == o.robot_pushes &&
         robot_contacts == o.robot_contacts && noise_generator == o.noise_generator;
}

bool WorldState::operator==(const WorldState& o) const {
  return step_count == o.step_count && time_s == o.time_s && robots == o.robots &&
         same(impulses, o.impulses);
}

void check_state_fits(const WorldState& state, const WorldSpec& spec) {
  require(state.robots.size() == spec.robots.size(),
          count_mismatch("robots", state.robots.size(), spec.robots.size()));
  for (std::size_t r = 0; r < state.robots.size(); ++r) {
    check_robot_fits(r, state.robots[r], spec.robots[r].model);
  }
  require(state.time_s == static_cast<double>(state.step_count) * spec.step_s,
          "time " + std::to_string(state.time_s) + " s is not step " +
              std::to_string(state.step_count) + " of " + std::to_string(spec.step_s) + " s");
  for (const ScheduledImpulse& impulse : state.impulses) {
    require(impulse.robot < spec.robots.size(), "an impulse for robot " +
                                                    std::to_string(impulse.robot) + " of " +
                                                    std::to_string(spec.robots.size()));
  }
}

}  // namespace icosa::sim::world
