#include "apps/icosa/sim_policy.hpp"

#include <memory>
#include <stdexcept>

#include "apps/icosa/cli_common.hpp"
#include "coordination/locomotion/flop_roll_playback.hpp"
#include "sim/config/config_error.hpp"

namespace icosa::cli {

sim::Vec3 goal_of(const std::string& text) {
  const auto comma = text.find(',');
  const auto x = finite_number(text.substr(0, comma));
  const auto y = comma == std::string::npos ? std::nullopt : finite_number(text.substr(comma + 1));
  if (!x || !y) {
    throw config::ConfigError("--goal '" + text +
                              "': use X,Y in metres, finite numbers (e.g. --goal 20,0)");
  }
  return sim::Vec3{*x, *y, 0.0};
}

SimPolicy::SimPolicy(const std::string& file, const std::vector<std::string>& goals,
                     double tolerance_m)
    : file_(file) {
  if (file_.empty()) {
    if (!goals.empty()) throw config::ConfigError("--goal needs a flop_roll --policy");
    return;
  }
  const std::string kind = locomotion::policy_kind(file_);
  if (kind == "openloop") {
    if (!goals.empty()) {
      throw config::ConfigError(file_ +
                                ": an open-loop policy rolls no particular way; --goal needs a "
                                "flop_roll policy");
    }
    openloop_ = locomotion::load_openloop_policy(file_);
    model_ = openloop_->model;
    control_period_s_ = openloop_->control_period_s;
  } else if (kind == "flop_roll") {
    if (goals.empty()) {
      throw config::ConfigError(file_ +
                                ": a flop_roll policy rolls toward a goal: give --goal X,Y");
    }
    flop_ = locomotion::load_flop_roll_policy(file_);
    model_ = flop_->model;
    control_period_s_ = flop_->control_period_s;
    for (const auto& goal : goals) route_.waypoints.push_back({goal_of(goal), std::nullopt});
    route_.tolerance_m = tolerance_m;
  } else {
    throw config::ConfigError(file_ + ": kind " + kind + " is not a policy (openloop, flop_roll)");
  }
}

void SimPolicy::attach(const sim::World& world) {
  for (std::size_t r = 0; given() && r < world.robot_count(); ++r) {
    const sim::TensegrityModel& model = world.spec().robots[r].model;
    try {
      if (openloop_) locomotion::check_policy_fits(*openloop_, model);
      if (flop_) locomotion::check_policy_fits(*flop_, model);
    } catch (const std::invalid_argument& error) {
      throw config::ConfigError(file_ + ": robot " + std::to_string(r) + ": " + error.what());
    }
    if (flop_) {
      drivers_.emplace_back(std::make_shared<locomotion::PooledFlopPolicy>(model, flop_->lengths));
      drivers_.back().set_route(route_);
      actuated_.push_back(locomotion::actuated_mask(flop_->actuated_muscles, model.muscles.size()));
    }
  }
  if (openloop_) player_.emplace(openloop_->signals, openloop_->control_period_s);
}

void SimPolicy::play(sim::World& world, long instant) {
  for (std::size_t r = 0; player_ && r < world.robot_count(); ++r) {
    world.set_targets(r, player_->targets_at(instant));
  }
  for (std::size_t r = 0; r < drivers_.size(); ++r) {
    locomotion::drive_robot(world, r, drivers_[r], actuated_[r]);
  }
}

void SimPolicy::describe(std::size_t r, const sim::Vec3& start, const sim::Vec3& end,
                         nlohmann::ordered_json& robot) const {
  if (r >= drivers_.size()) return;
  const auto& driver = drivers_[r];
  const sim::Vec3& goal = route_.waypoints.back().goal_m;
  robot["goal_m"] = {goal.x, goal.y};
  robot["tolerance_m"] = route_.tolerance_m;
  robot["distance_to_goal_m"] = {{"start", locomotion::horizontal_distance(start, goal)},
                                 {"end", locomotion::horizontal_distance(end, goal)}};
  robot["reached"] = driver.reached();
  if (driver.reached()) robot["reached_time_s"] = driver.reached_time_s();
  robot["waypoints_passed"] = driver.waypoints_passed();
  robot["faces_entered"] = driver.controller().faces_entered();
}

}  // namespace icosa::cli
