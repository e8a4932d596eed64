#pragma once

#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sim/world/episode.hpp"
#include "sim/world/world.hpp"

// `icosa sim --policy FILE [--goal X,Y ...]`: the policy every robot plays, open loop or flop
// and roll, as its controller in the episode loop (sim/world/episode.hpp): an open-loop
// player's targets at control instant k, or a flop-and-roll driver's from what the robot
// senses then (the instants and decisions of the learner's episodes).
namespace icosa::apps::cli {

// --goal X,Y as a point; a ConfigError otherwise.
sim::geometry::Vec3 goal_of(const std::string& text);

class SimPolicy {
 public:
  virtual ~SimPolicy() = default;
  // The robot model the policy was learned on.
  virtual const std::string& model() const = 0;
  virtual double control_period_s() const = 0;
  // Checks the policy fits every robot and sets up their controllers.
  virtual void attach(const sim::world::World& world) = 0;
  // Robot r's controller (after attach).
  virtual sim::world::Controller* controller(std::size_t r) = 0;
  // final.json's account of robot r's route, from its outcome (nothing by default).
  virtual void describe(std::size_t /*r*/, const sim::world::EpisodeOutcome& /*outcome*/,
                        nlohmann::ordered_json& /*robot*/) const {}
};

// How the policy is played: flop and roll's route (--goal, in order, and --tolerance).
struct SimPolicyOptions {
  std::vector<std::string> goals;
  double tolerance_m = 1.0;
};

// The policy in `file`, loaded by the registered kind its `kind:` names (an unknown kind is a
// ConfigError listing the known ones). No file: no policy (goals are then an error).
std::unique_ptr<SimPolicy> load_sim_policy(const std::string& file,
                                           const SimPolicyOptions& options);

// The kinds, each in a file of its own.
std::unique_ptr<SimPolicy> load_openloop_sim_policy(const std::string& file,
                                                    const SimPolicyOptions& options);
std::unique_ptr<SimPolicy> load_flop_roll_sim_policy(const std::string& file,
                                                     const SimPolicyOptions& options);

// Runs `check` (a check_policy_fits) for robot r; its std::invalid_argument becomes a
// ConfigError naming the file and the robot.
void check_fits(const std::string& file, std::size_t robot, const std::function<void()>& check);

}  // namespace icosa::apps::cli
