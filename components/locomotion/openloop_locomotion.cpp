#include "components/locomotion/openloop_locomotion.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "components/runtime/message_time.hpp"
#include "coordination/locomotion/openloop_policy.hpp"
#include "sim/config/atomic_file.hpp"

namespace icosa::components {

void OpenLoopLocomotion::on_configure(runtime::Parameters& params) {
  policy_file_ = params.get<std::string>("policy_file", "");
  if (policy_file_.empty()) params.fields().child("policy_file").fail("policy_file is required");
  const locomotion::OpenLoopPolicy policy = locomotion::load_openloop_policy(policy_file_);
  constexpr std::size_t kCommandMuscles = 24;  // MuscleCommand's array
  if (policy.signals.size() > kCommandMuscles) {
    throw config::ConfigError(policy_file_ + ": " + std::to_string(policy.signals.size()) +
                              " signals; muscle_command carries at most 24");
  }
  player_.emplace(policy.signals, policy.control_period_s);
  mask_ = static_cast<std::uint32_t>((1ull << policy.signals.size()) - 1);
  robot_id_ = params.get<std::uint32_t>("robot_id", 0);
  summary_file_ = params.get<std::string>("summary_file", "");
  out_ = create_publisher(runtime::topics::muscle_command);
  create_subscription(runtime::topics::clock, [this](const msg::Clock& c) { on_clock(c); });
  runtime::SubscriptionOptions mine;
  mine.robot_id = robot_id_;
  create_subscription(
      runtime::topics::robot_state, [this](const msg::RobotState& s) { on_state(s); }, mine);
}

void OpenLoopLocomotion::on_state(const msg::RobotState& state) {
  const auto& p = state.body_pose().position_m();
  const Seen seen{runtime::seconds_of(state.stamp()), p.x(), p.y(), p.z()};
  if (!first_) first_ = seen;
  if (!last_ || seen.time_s >= last_->time_s) {
    last_ = seen;
    last_state_time_s_.store(seen.time_s);
  }
}

void OpenLoopLocomotion::on_clock(const msg::Clock& clock) {
  if (!first_) return;  // not before we know where the robot starts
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
  msg::MuscleCommand out;
  out.robot_id(robot_id_);
  out.stamp(runtime::to_message_time(
      runtime::from_seconds(static_cast<double>(instant) * player_->control_period_s())));
  const std::vector<double> targets = player_->targets_at(instant);
  for (std::size_t m = 0; m < targets.size(); ++m) out.target_rest_lengths_m()[m] = targets[m];
  out.active_mask(mask_);
  out_.publish(out);
  ++commands_;
}

double OpenLoopLocomotion::distance_m() const {
  if (!first_ || !last_) return 0.0;
  return std::hypot(last_->x - first_->x, last_->y - first_->y);
}

void OpenLoopLocomotion::on_finish() {
  if (!summary_file_.empty()) write_summary();
}

void OpenLoopLocomotion::write_summary() const {
  nlohmann::ordered_json summary;
  summary["robot_id"] = robot_id_;
  summary["policy_file"] = policy_file_;
  summary["commands"] = commands_.load();
  if (first_ && last_) {
    summary["start_time_s"] = first_->time_s;
    summary["end_time_s"] = last_->time_s;
    summary["start_com_m"] = {first_->x, first_->y, first_->z};
    summary["end_com_m"] = {last_->x, last_->y, last_->z};
    summary["distance_m"] = distance_m();
  }
  config::write_file_atomically(summary_file_, summary.dump(2) + "\n");
  log("summary written to " + summary_file_);
}

}  // namespace icosa::components
