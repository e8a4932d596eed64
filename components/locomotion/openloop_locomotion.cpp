#include "components/locomotion/openloop_locomotion.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "components/locomotion/muscle_command_sample.hpp"
#include "components/runtime/message_time.hpp"
#include "coordination/locomotion/openloop/openloop_policy.hpp"
#include "sim/config/atomic_file.hpp"
#include "sim/world/world_file.hpp"

namespace icosa::components::locomotion {

void OpenLoopLocomotion::on_configure(runtime::Parameters& params) {
  robot_id_ = params.get<std::uint32_t>("robot_id", 0);
  summary_file_ = params.get<std::string>("summary_file", "");
  // Last of the parameters: `icosa components --params` lists those before it.
  policy_file_ = params.require_input_file("policy_file").string();
  const coordination::locomotion::openloop::OpenLoopPolicy policy =
      coordination::locomotion::openloop::load_openloop_policy(policy_file_);
  constexpr std::size_t kCommandMuscles = 24;  // MuscleCommand's array
  if (policy.signals.size() > kCommandMuscles) {
    throw sim::config::ConfigError(policy_file_ + ": " + std::to_string(policy.signals.size()) +
                                   " signals; muscle_command carries at most 24");
  }
  player_.emplace(policy.signals, policy.control_period_s);
  model_name_ = sim::world::load_model_by_name(policy.model).name;
  mask_ = static_cast<std::uint32_t>((1ull << policy.signals.size()) - 1);
  out_ = create_publisher(runtime::topics::muscle_command);
  create_subscription(runtime::topics::clock, [this](const msg::Clock& c) { on_clock(c); });
  runtime::SubscriptionOptions mine;
  mine.robot_id = robot_id_;
  create_subscription(
      runtime::topics::robot_state, [this](const msg::RobotState& s) { on_state(s); }, mine);
}

void OpenLoopLocomotion::on_state(const msg::RobotState& state) {
  const auto& p = state.body_pose().position_m();
  const double time_s = runtime::seconds_of(state.stamp());
  if (!track_.last() || time_s >= track_.last()->time_s) {  // a late state is not the end
    track_.see(time_s, {p.x(), p.y(), p.z()});
    last_state_time_s_.store(time_s);
  }
}

void OpenLoopLocomotion::on_clock(const msg::Clock& clock) {
  if (!track_.first()) return;  // not before we know where the robot starts
  const std::int64_t now_ns = runtime::from_message_time(clock.sim_time()).count();
  const long instant = player_->instant_at(now_ns);
  if (instant > last_instant_) {
    last_instant_ = instant;
    command(instant);
  } else if (instant == last_instant_ &&
             now_ns ==
                 runtime::from_seconds(static_cast<double>(instant) * player_->control_period_s())
                     .count()) {
    command(instant);  // the world is still at this instant: our command may have been lost
  }
}

void OpenLoopLocomotion::command(long instant) {
  out_.publish(muscle_command_sample(
      robot_id_, runtime::from_seconds(static_cast<double>(instant) * player_->control_period_s()),
      player_->targets_at(instant), mask_, model_name_));
  ++commands_;
}

double OpenLoopLocomotion::distance_m() const { return track_.distance_m(); }

void OpenLoopLocomotion::on_finish() {
  if (!summary_file_.empty()) write_summary();
}

void OpenLoopLocomotion::write_summary() const {
  nlohmann::ordered_json summary = locomotion_summary(robot_id_, policy_file_, commands_.load());
  track_.add_to(summary);
  sim::config::write_file_atomically(summary_file_, summary.dump(2) + "\n");
  log("summary written to " + summary_file_);
}

}  // namespace icosa::components::locomotion
