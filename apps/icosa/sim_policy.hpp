#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "coordination/locomotion/flop_roll_driver.hpp"
#include "coordination/locomotion/flop_roll_policy.hpp"
#include "coordination/locomotion/openloop_player.hpp"
#include "coordination/locomotion/openloop_policy.hpp"
#include "sim/world/world.hpp"

// `icosa sim --policy FILE [--goal X,Y ...]`: the policy every robot plays, open loop or flop
// and roll, set at every control instant k of the headless run: an open-loop player's targets
// at k, or a flop-and-roll driver's from what the robot senses then (the instants and
// decisions of the learner's episodes).
namespace icosa::cli {

// --goal X,Y as a point; a ConfigError otherwise.
sim::Vec3 goal_of(const std::string& text);

class SimPolicy {
 public:
  // No file: no policy (goals are then an error).
  SimPolicy(const std::string& file, const std::vector<std::string>& goals, double tolerance_m);

  bool given() const { return !file_.empty(); }
  const std::string& model() const { return model_; }
  double control_period_s() const { return control_period_s_; }

  // Checks the policy fits every robot and sets up their controllers.
  void attach(const sim::World& world);
  void play(sim::World& world, long instant);
  // final.json's account of robot r's route (nothing for an open-loop policy).
  void describe(std::size_t r, const sim::Vec3& start, const sim::Vec3& end,
                nlohmann::ordered_json& robot) const;

 private:
  std::string file_, model_;
  double control_period_s_ = 0.1;
  std::optional<locomotion::OpenLoopPolicy> openloop_;
  std::optional<locomotion::FlopRollPolicy> flop_;
  locomotion::FlopRollRoute route_;
  std::optional<locomotion::OpenLoopPlayer> player_;
  std::vector<locomotion::FlopRollDriver> drivers_;
  std::vector<std::uint32_t> actuated_;  // per robot, the policy's motor mask
};

}  // namespace icosa::cli
