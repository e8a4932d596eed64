#include "sim/world/robot_collisions.hpp"

#include <algorithm>

#include "sim/geometry/vec3_math.hpp"
#include "sim/world/capsule_contact.hpp"

namespace icosa::sim::world {
namespace {

geometry::Vec3 point_velocity(const RodKinematics& rod, const geometry::Vec3& point) {
  return rod.velocity + cross(rod.angular_velocity, point - rod.centre);
}

void collide_pair(const WorldSpec& spec, const std::vector<std::vector<RodKinematics>>& kinematics,
                  std::vector<RobotRuntime>& runtimes, std::size_t i, std::size_t j) {
  const model::ContactSpec& ci = spec.robots[i].model.contact;
  const model::ContactSpec& cj = spec.robots[j].model.contact;
  const double stiffness = 0.5 * (ci.stiffness_n_m + cj.stiffness_n_m);
  const double dissipation = 0.5 * (ci.dissipation_s_m + cj.dissipation_s_m);
  RobotState& robot_i = runtimes[i].state;
  RobotState& robot_j = runtimes[j].state;
  for (std::size_t k = 0; k < kinematics[i].size(); ++k) {
    const RodKinematics& p = kinematics[i][k];
    for (std::size_t l = 0; l < kinematics[j].size(); ++l) {
      const RodKinematics& q = kinematics[j][l];
      const double apart = p.half_length + q.half_length + p.radius + q.radius;
      if (norm(p.centre - q.centre) > apart) continue;
      const CapsuleOverlap o = capsule_overlap(p.a, p.b, p.radius, q.a, q.b, q.radius);
      if (!o.touching) continue;
      const double approach = -dot(point_velocity(p, o.on_p) - point_velocity(q, o.on_q), o.normal);
      const double size = hunt_crossley_force(stiffness, dissipation, o.depth_m, approach);
      const geometry::Vec3 force = size * o.normal;
      robot_i.robot_pushes[k].torque_n_m += cross(o.on_p - p.centre, force);
      robot_i.robot_pushes[k].force_n += force;
      robot_j.robot_pushes[l].torque_n_m -= cross(o.on_q - q.centre, force);
      robot_j.robot_pushes[l].force_n -= force;
      ++robot_i.robot_contacts;
      ++robot_j.robot_contacts;
    }
  }
}

}  // namespace

void collide_robots(const WorldSpec& spec,
                    const std::vector<std::vector<RodKinematics>>& kinematics,
                    std::vector<RobotRuntime>& runtimes) {
  const std::size_t robots = runtimes.size();
  std::vector<geometry::Vec3> centre(robots);
  std::vector<double> reach(robots, 0.0);
  for (std::size_t r = 0; r < robots; ++r) {
    RobotState& robot = runtimes[r].state;
    std::fill(robot.robot_pushes.begin(), robot.robot_pushes.end(), RodPush{});
    robot.robot_contacts = 0;
    for (const RodKinematics& rod : kinematics[r]) centre[r] += rod.centre;
    centre[r] = (1.0 / static_cast<double>(kinematics[r].size())) * centre[r];
    for (const RodKinematics& rod : kinematics[r]) {
      reach[r] = std::max(reach[r], norm(rod.centre - centre[r]) + rod.half_length + rod.radius);
    }
  }
  for (std::size_t i = 0; i < robots; ++i) {
    for (std::size_t j = i + 1; j < robots; ++j) {
      if (norm(centre[i] - centre[j]) > reach[i] + reach[j]) continue;
      collide_pair(spec, kinematics, runtimes, i, j);
    }
  }
}

}  // namespace icosa::sim::world
