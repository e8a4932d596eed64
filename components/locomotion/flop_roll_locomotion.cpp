#include "components/locomotion/flop_roll_locomotion.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "components/locomotion/muscle_command_sample.hpp"
#include "components/runtime/message_time.hpp"
#include "components/vector_message.hpp"
#include "coordination/locomotion/flop_roll/flop_roll_policy.hpp"
#include "sim/config/atomic_file.hpp"
#include "sim/world/world_file.hpp"

namespace icosa::components::locomotion {

namespace flop_roll = coordination::locomotion::flop_roll;
namespace {

constexpr std::size_t kCommandMuscles = 24;  // MuscleCommand's array
constexpr std::size_t kRodEnds = 12;         // RobotState's arrays

}  // namespace

void FlopRollLocomotion::on_configure(runtime::Parameters& params) {
  robot_id_ = params.get<std::uint32_t>("robot_id", 0);
  tolerance_m_ = params.get_in_range("tolerance_m", 1.0, 0.0, 1e6);
  summary_file_ = params.get<std::string>("summary_file", "");
  const auto follow = params.get<std::string>("follow", "any");
  if (follow != "any" && follow != "goal" && follow != "path") {
    params.fields().child("follow").fail("follow is any, goal or path (not '" + follow + "')");
  }
  follow_goal_ = follow != "path";
  follow_path_ = follow != "goal";
  const auto goal = params.get<std::vector<double>>("goal_m", {});
  if (!goal.empty() && goal.size() != 2) {
    params.field("goal_m").fail("goal_m is [x, y] in metres");
  }
  // Last of the parameters: `icosa components --params` lists those before it.
  policy_file_ = params.require_input_file("policy_file").string();
  const flop_roll::FlopRollPolicy policy = flop_roll::load_flop_roll_policy(policy_file_);
  const sim::model::TensegrityModel model = sim::world::load_model_by_name(policy.model);
  try {
    flop_roll::check_policy_fits(policy, model);
  } catch (const std::invalid_argument& error) {
    throw sim::config::ConfigError(policy_file_ + ": " + error.what());
  }
  if (model.muscles.size() > kCommandMuscles || model.nodes.size() != kRodEnds) {
    throw sim::config::ConfigError(
        policy_file_ + ": model " + policy.model +
        " does not fit robot_state (12 rod ends) and muscle_command (24)");
  }
  policy_ = std::make_shared<flop_roll::PooledFlopPolicy>(model, policy.lengths);
  actuated_ = flop_roll::actuated_mask(policy.actuated_muscles, model.muscles.size());
  driver_.emplace(policy_);
  // The policy file holds control_period_s to at least 1e-4 s; never a period of 0 ns here.
  period_ns_ = std::max<std::int64_t>(1, runtime::from_seconds(policy.control_period_s).count());
  if (!goal.empty())
    route_to({{{sim::geometry::Vec3{goal[0], goal[1], 0.0}, std::nullopt}}, tolerance_m_});
  out_ = create_publisher(runtime::topics::muscle_command);
  runtime::SubscriptionOptions mine;
  mine.robot_id = robot_id_;
  create_subscription(
      runtime::topics::robot_state, [this](const msg::RobotState& s) { on_state(s); }, mine);
  create_subscription(
      runtime::topics::muscle_state, [this](const msg::MuscleState& m) { on_muscles(m); }, mine);
  if (follow_goal_) {
    create_subscription(
        runtime::topics::goal, [this](const msg::Goal& g) { on_goal(g); }, mine);
  }
  if (follow_path_) {
    create_subscription(
        runtime::topics::path, [this](const msg::Path& p) { on_path(p); }, mine);
  }
}

void FlopRollLocomotion::route_to(flop_roll::FlopRollRoute route) {
  driver_->set_route(std::move(route));
  start_distance_m_.reset();  // measured from the next state
  reached_.store(false);
}

template <class Message>
bool FlopRollLocomotion::trusted(const Message& sample, DroppedSamples& dropped,
                                 const char* topic) {
  if (all_finite(sample)) return true;
  if (dropped.count(robot_id_)) {
    report(runtime::StatusLevel::warning,
           std::string("dropped a ") + topic + " for robot " + std::to_string(robot_id_) +
               " with a number that is not finite (NaN or infinity): the robot keeps its route "
               "(later ones are dropped and counted silently)");
  }
  return false;
}

void FlopRollLocomotion::on_goal(const msg::Goal& goal) {
  if (!trusted(goal, dropped_goals_, "goal")) return;
  const double tolerance = goal.tolerance_m() > 0.0 ? goal.tolerance_m() : tolerance_m_;
  const sim::geometry::Vec3 target = vec_of(goal.target_m());
  if (driver_->has_route() && driver_->route().waypoints.size() == 1 &&
      driver_->route().waypoints[0].goal_m.x == target.x &&
      driver_->route().waypoints[0].goal_m.y == target.y &&
      driver_->route().tolerance_m == tolerance) {
    return;  // the same goal again (a coordinator repeats its goals)
  }
  route_to({{{target, std::nullopt}}, tolerance});
}

void FlopRollLocomotion::on_path(const msg::Path& path) {
  if (path.waypoints_m().empty() || !trusted(path, dropped_paths_, "path")) return;
  flop_roll::FlopRollRoute route;
  route.tolerance_m = tolerance_m_;
  for (const auto& w : path.waypoints_m()) route.waypoints.push_back({vec_of(w), std::nullopt});
  route_to(std::move(route));
}

void FlopRollLocomotion::on_muscles(const msg::MuscleState& muscles) {
  if (!trusted(muscles, dropped_muscles_, "muscle_state")) return;
  const std::size_t count = policy_->model().muscles.size();
  rest_lengths_m_.assign(muscles.rest_lengths_m().begin(),
                         muscles.rest_lengths_m().begin() + static_cast<long>(count));
  if (const auto state = pairing_.on_muscles(runtime::from_message_time(muscles.stamp()).count())) {
    control(*state);
  }
}

void FlopRollLocomotion::on_state(const msg::RobotState& state) {
  if (!trusted(state, dropped_states_, "robot_state")) return;
  if (const auto ready = pairing_.on_state(state)) control(*ready);
}

void FlopRollLocomotion::control(const msg::RobotState& state) {
  const std::int64_t now_ns = runtime::from_message_time(state.stamp()).count();
  const double now_s = runtime::seconds_of(state.stamp());
  flop_roll::FlopRollSensing sensing;
  sensing.node_in_contact.assign(state.rod_end_in_contact().begin(),
                                 state.rod_end_in_contact().end());
  const auto& q = state.body_pose().orientation();
  sensing.orientation = {q.w(), q.x(), q.y(), q.z()};
  sensing.position_m = vec_of(state.body_pose().position_m());
  sensing.leaning = state.leaning();
  sensing.rest_lengths_m = rest_lengths_m_;
  track_.see(now_s, sensing.position_m);
  last_state_time_s_.store(now_s);
  if (driver_->has_route() && !start_distance_m_) {
    start_distance_m_ = sim::geometry::horizontal_distance(
        sensing.position_m, driver_->route().waypoints.back().goal_m);
  }
  const long instant = static_cast<long>(now_ns / period_ns_);
  if (instant > last_instant_) {
    last_instant_ = instant;
    if (const auto targets = driver_->update(sensing, now_s)) {
      targets_ = *targets;
      mask_ = actuated_;
    } else {
      mask_ = 0;  // keep what the motors have
    }
    reached_.store(driver_->reached());
    publish(now_ns);
  } else if (now_ns == last_stamp_ns_) {
    publish(now_ns);  // the world is still at this instant: our command may have been lost
  }
}

void FlopRollLocomotion::publish(std::int64_t stamp_ns) {
  out_.publish(muscle_command_sample(robot_id_, runtime::Timestamp(stamp_ns), targets_, mask_,
                                     policy_->model().name));
  last_stamp_ns_ = stamp_ns;
  ++commands_;
}

void FlopRollLocomotion::on_finish() {
  if (!summary_file_.empty()) write_summary();
}

void FlopRollLocomotion::write_summary() const {
  nlohmann::ordered_json summary = locomotion_summary(robot_id_, policy_file_, commands_.load());
  summary["faces_entered"] = driver_->controller().faces_entered();
  track_.add_to(summary);
  if (driver_->has_route()) {
    const sim::geometry::Vec3& goal = driver_->route().waypoints.back().goal_m;
    summary["goal_m"] = {goal.x, goal.y};
    summary["tolerance_m"] = driver_->route().tolerance_m;
    if (start_distance_m_ && track_.last()) {
      summary["distance_to_goal_m"] = {
          {"start", *start_distance_m_},
          {"end", sim::geometry::horizontal_distance(track_.last()->com_m, goal)}};
    }
    summary["reached"] = driver_->reached();
    if (driver_->reached()) summary["reached_time_s"] = driver_->reached_time_s();
    summary["waypoints_passed"] = driver_->waypoints_passed();
  }
  sim::config::write_file_atomically(summary_file_, summary.dump(2) + "\n");
  log("summary written to " + summary_file_);
}

}  // namespace icosa::components::locomotion
