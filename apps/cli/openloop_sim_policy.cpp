#include <optional>

#include "apps/cli/sim_policy.hpp"
#include "coordination/locomotion/openloop/openloop_playback.hpp"
#include "coordination/locomotion/openloop/openloop_player.hpp"
#include "coordination/locomotion/openloop/openloop_policy.hpp"
#include "sim/config/config_error.hpp"

namespace icosa::apps::cli {

namespace openloop = coordination::locomotion::openloop;
namespace {

// Every robot plays the policy's signals: the targets of control instant k.
class OpenLoopSimPolicy : public SimPolicy {
 public:
  OpenLoopSimPolicy(std::string file, openloop::OpenLoopPolicy policy)
      : file_(std::move(file)), policy_(std::move(policy)) {}

  const std::string& model() const override { return policy_.model; }
  double control_period_s() const override { return policy_.control_period_s; }

  void attach(const sim::world::World& world) override {
    for (std::size_t r = 0; r < world.robot_count(); ++r) {
      check_fits(file_, r,
                 [&] { openloop::check_policy_fits(policy_, world.spec().robots[r].model); });
    }
    player_.emplace(policy_.signals, policy_.control_period_s);
    controller_.emplace(*player_);
  }

  // One controller for all: it keeps nothing of its own robot.
  sim::world::Controller* controller(std::size_t /*r*/) override { return &*controller_; }

 private:
  std::string file_;
  openloop::OpenLoopPolicy policy_;
  std::optional<openloop::OpenLoopPlayer> player_;
  std::optional<openloop::OpenLoopController> controller_;
};

}  // namespace

std::unique_ptr<SimPolicy> load_openloop_sim_policy(const std::string& file,
                                                    const SimPolicyOptions& options) {
  if (!options.goals.empty()) {
    throw sim::config::ConfigError(file +
                                   ": an open-loop policy rolls no particular way; --goal needs a "
                                   "flop_roll policy");
  }
  return std::make_unique<OpenLoopSimPolicy>(file, openloop::load_openloop_policy(file));
}

}  // namespace icosa::apps::cli
