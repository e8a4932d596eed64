#include "sim/world/muscle_motors.hpp"

#include <algorithm>

namespace icosa::sim::world {

void update_motors(RobotRuntime& runtime, const model::MotorSpec& motor, double speed_factor,
                   double dt) {
  RobotState& robot = runtime.state;
  const double nominal = motor.speed_m_s * speed_factor * dt;
  for (std::size_t i = 0; i < robot.rest_lengths_m.size(); ++i) {
    double& rest = robot.rest_lengths_m[i];
    const double before = rest;
    if (runtime.tensions_n[i] > motor.tension_limit_n) {
      if (rest >= motor.max_rest_length_m) robot.infeasible = true;
      rest = std::min(motor.max_rest_length_m, rest + nominal);
    } else if (const double gap = robot.targets_m[i] - rest; gap != 0.0) {
      const double move = nominal * (1.0 + robot.motor_noise[i]);
      rest += move >= 0.0 ? std::clamp(gap, -move, move) : (gap > 0.0 ? move : -move);
      rest = std::clamp(rest, motor.min_rest_length_m, motor.max_rest_length_m);
    }
    robot.reel_speed_m_s[i] = (before - rest) / dt;
  }
}

void draw_motor_noise(RobotState& robot, std::size_t muscle, double noise_percent) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  robot.motor_noise[muscle] =
      noise_percent > 0.0 ? unit(robot.noise_generator) * noise_percent / 100.0 : 0.0;
}

}  // namespace icosa::sim::world
