#include <memory>

#include "apps/cli/sim_policy.hpp"
#include "coordination/locomotion/flop_roll/flop_roll_playback.hpp"
#include "coordination/locomotion/flop_roll/flop_roll_policy.hpp"
#include "sim/config/config_error.hpp"

namespace icosa::apps::cli {

namespace flop_roll = coordination::locomotion::flop_roll;
namespace {

// Every robot rolls along the route by flop and roll, its driver deciding from what the robot
// senses at each control instant.
class FlopRollSimPolicy : public SimPolicy {
 public:
  FlopRollSimPolicy(std::string file, flop_roll::FlopRollPolicy policy,
                    flop_roll::FlopRollRoute route)
      : file_(std::move(file)), policy_(std::move(policy)), route_(std::move(route)) {}

  const std::string& model() const override { return policy_.model; }
  double control_period_s() const override { return policy_.control_period_s; }

  void attach(const sim::world::World& world) override {
    for (std::size_t r = 0; r < world.robot_count(); ++r) {
      const sim::model::TensegrityModel& model = world.spec().robots[r].model;
      check_fits(file_, r, [&] { flop_roll::check_policy_fits(policy_, model); });
      players_.emplace_back(flop_roll::FlopRollRobot{
          std::make_shared<flop_roll::PooledFlopPolicy>(model, policy_.lengths), route_,
          flop_roll::actuated_mask(policy_.actuated_muscles, model.muscles.size()), nullptr});
    }
  }

  sim::world::Controller* controller(std::size_t r) override { return &players_.at(r); }

  void describe(std::size_t r, const sim::world::EpisodeOutcome& outcome,
                nlohmann::ordered_json& robot) const override {
    const auto& driver = players_[r].driver();
    const sim::geometry::Vec3& goal = route_.waypoints.back().goal_m;
    robot["goal_m"] = {goal.x, goal.y};
    robot["tolerance_m"] = route_.tolerance_m;
    robot["distance_to_goal_m"] = {{"start", outcome.start_distance_to_goal_m},
                                   {"end", outcome.end_distance_to_goal_m}};
    robot["reached"] = driver.reached();
    if (driver.reached()) robot["reached_time_s"] = driver.reached_time_s();
    robot["waypoints_passed"] = driver.waypoints_passed();
    robot["faces_entered"] = driver.controller().faces_entered();
  }

 private:
  std::string file_;
  flop_roll::FlopRollPolicy policy_;
  flop_roll::FlopRollRoute route_;
  std::vector<flop_roll::FlopRollPlayer> players_;  // per robot, with the policy's motor mask
};

}  // namespace

std::unique_ptr<SimPolicy> load_flop_roll_sim_policy(const std::string& file,
                                                     const SimPolicyOptions& options) {
  if (options.goals.empty()) {
    throw sim::config::ConfigError(file +
                                   ": a flop_roll policy rolls toward a goal: give --goal X,Y");
  }
  flop_roll::FlopRollPolicy policy = flop_roll::load_flop_roll_policy(file);
  flop_roll::FlopRollRoute route;
  for (const auto& goal : options.goals) route.waypoints.push_back({goal_of(goal), std::nullopt});
  route.tolerance_m = options.tolerance_m;
  return std::make_unique<FlopRollSimPolicy>(file, std::move(policy), std::move(route));
}

}  // namespace icosa::apps::cli
