#include "components/demo/demo_commander.hpp"

#include <cmath>

#include "components/runtime/message_time.hpp"
#include "components/runtime/robot_ids_parameter.hpp"

namespace icosa::components::demo {

void DemoCommander::on_configure(runtime::Parameters& params) {
  robot_ids_ = runtime::read_robot_ids(params, "robot_ids", {0});
  const double rate_hz = params.get_in_range("rate_hz", 2.0, 0.01, 1000.0);
  period_s_ = params.get_in_range("period_s", 8.0, 0.01, 1e6);
  min_m_ = params.get_in_range("min_rest_length_m", 0.7, 0.01, 10.0);
  max_m_ = params.get_in_range("max_rest_length_m", 1.1, 0.01, 10.0);
  if (max_m_ < min_m_) {
    params.fields().child("max_rest_length_m").fail("must not be below min_rest_length_m");
  }
  out_ = create_publisher(runtime::topics::muscle_command);
  create_timer_hz(rate_hz, [this] { send(); });
}

void DemoCommander::send() {
  const double t = runtime::to_seconds(now());
  const double mid = 0.5 * (min_m_ + max_m_);
  const double amplitude = 0.5 * (max_m_ - min_m_);
  for (const auto id : robot_ids_) {
    msg::MuscleCommand command;
    command.robot_id(id);
    command.stamp(runtime::to_message_time(now()));
    for (std::size_t i = 0; i < command.target_rest_lengths_m().size(); ++i) {
      const double phase = 2.0 * M_PI * static_cast<double>(i) / 24.0;
      command.target_rest_lengths_m()[i] =
          mid + amplitude * std::sin(2.0 * M_PI * t / period_s_ + phase);
    }
    command.active_mask(0xFFFFFFu);
    out_.publish(command);
  }
}

}  // namespace icosa::components::demo
