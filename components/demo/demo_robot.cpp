#include "components/demo/demo_robot.hpp"

#include <algorithm>
#include <cmath>

#include "components/runtime/message_time.hpp"
#include "components/runtime/robot_ids_parameter.hpp"

namespace icosa::components::demo {
void DemoRobot::on_configure(runtime::Parameters& params) {
  const auto ids = runtime::read_robot_ids(params, "robot_ids", {0});
  rate_hz_ = params.get_in_range("rate_hz", 20.0, 0.1, 1000.0);
  radius_m_ = params.get_in_range("circle_radius_m", 2.0, 0.0, 1e4);
  speed_m_s_ = params.get_in_range("speed_m_s", 0.2, 0.0, 100.0);
  motor_speed_m_s_ = params.get_in_range("motor_speed_m_s", 0.2, 1e-6, 100.0);
  stiffness_n_m_ = params.get_in_range("stiffness_n_m", 3000.0, 0.0, 1e7);
  const double rest = params.get_in_range("initial_rest_length_m", 0.85, 0.01, 10.0);
  for (const auto id : ids) {
    index_of_[id] = robots_.size();
    Robot robot{id, {}, {}};
    robot.rest_lengths_m.fill(rest);
    robot.targets_m.fill(rest);
    robots_.push_back(robot);
  }
  state_out_ = create_publisher(runtime::topics::ground_truth);
  muscles_out_ = create_publisher(runtime::topics::muscle_state);
  create_subscription(runtime::topics::muscle_command,
                      [this](const msg::MuscleCommand& command) { on_command(command); });
  create_timer_hz(rate_hz_, [this] { step(); });
}

void DemoRobot::on_command(const msg::MuscleCommand& command) {
  const auto found = index_of_.find(command.robot_id());
  if (found == index_of_.end()) return;  // Another host's robot.
  if (!all_finite(command)) {  // untrusted input: a NaN target would spread to muscle_state
    if (dropped_commands_.count(command.robot_id())) {
      report(runtime::StatusLevel::warning,
             "dropped a muscle_command for robot " + std::to_string(command.robot_id()) +
                 " with a target that is not a finite number: it keeps its last targets");
    }
    return;
  }
  Robot& robot = robots_[found->second];
  for (std::size_t i = 0; i < robot.targets_m.size(); ++i) {
    if (command.active_mask() & (1u << i)) robot.targets_m[i] = command.target_rest_lengths_m()[i];
  }
}

void DemoRobot::step() {
  const double t = runtime::to_seconds(now());
  if (!started_) {
    start_s_ = t;
    started_ = true;
  }
  const double max_change = motor_speed_m_s_ / rate_hz_;
  for (Robot& robot : robots_) {
    for (std::size_t i = 0; i < robot.rest_lengths_m.size(); ++i) {
      const double error = robot.targets_m[i] - robot.rest_lengths_m[i];
      robot.rest_lengths_m[i] += std::clamp(error, -max_change, max_change);
    }
    publish_robot(robot, t - start_s_);
  }
}

void DemoRobot::publish_robot(const Robot& robot, double t) {
  // Robots start evenly spread on the circle and glide at speed_m_s.
  const double phase = 2.0 * M_PI * static_cast<double>(index_of_.at(robot.id)) /
                       static_cast<double>(robots_.size());
  const double omega = radius_m_ > 0.0 ? speed_m_s_ / radius_m_ : 0.0;
  const double angle = phase + omega * t;
  // The rigid shape rests on its lowest rod ends (identity orientation).
  double lowest_z = 0.0;
  for (const auto& node : shape_.nodes) lowest_z = std::min(lowest_z, node.z);
  const double lift = -lowest_z;
  const sim::geometry::Vec3 centre{radius_m_ * std::cos(angle), radius_m_ * std::sin(angle), lift};

  msg::GroundTruth state;
  state.robot_id(robot.id);
  state.stamp(runtime::to_message_time(now()));
  state.body_pose().position_m().x(centre.x);
  state.body_pose().position_m().y(centre.y);
  state.body_pose().position_m().z(centre.z);
  state.body_pose().orientation().w(1.0);
  state.body_velocity().linear_m_s().x(-speed_m_s_ * std::sin(angle));
  state.body_velocity().linear_m_s().y(speed_m_s_ * std::cos(angle));
  for (std::size_t i = 0; i < shape_.nodes.size(); ++i) {
    const sim::geometry::Vec3& node = shape_.nodes[i];
    auto& out = state.rod_end_positions_m()[i];
    out.x(centre.x + node.x);
    out.y(centre.y + node.y);
    out.z(centre.z + node.z);
    state.rod_end_in_contact()[i] = node.z <= lowest_z + 1e-9;
  }
  state.base_face(-1);
  state_out_.publish(state);

  msg::MuscleState muscles;
  muscles.robot_id(robot.id);
  muscles.stamp(state.stamp());
  for (std::size_t i = 0; i < shape_.cables.size(); ++i) {
    const auto [from, to] = shape_.cables[i];
    const double length = sim::geometry::distance(shape_.nodes[from], shape_.nodes[to]);
    muscles.rest_lengths_m()[i] = robot.rest_lengths_m[i];
    muscles.lengths_m()[i] = length;
    muscles.tensions_n()[i] = stiffness_n_m_ * std::max(0.0, length - robot.rest_lengths_m[i]);
  }
  muscles_out_.publish(muscles);
}

}  // namespace icosa::components::demo
