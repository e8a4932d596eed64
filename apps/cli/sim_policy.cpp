#include "apps/cli/sim_policy.hpp"

#include <stdexcept>

#include "apps/cli/cli_common.hpp"
#include "apps/cli/kind_registry.hpp"
#include "coordination/locomotion/flop_roll/flop_roll_policy.hpp"
#include "sim/config/config_error.hpp"

namespace icosa::apps::cli {
namespace {

using SimPolicyLoader =
    std::function<std::unique_ptr<SimPolicy>(const std::string&, const SimPolicyOptions&)>;

const KindRegistry<SimPolicyLoader>& policy_kinds() {
  static const auto kinds = KindRegistry<SimPolicyLoader>("a policy", ", ")
                                .add("openloop", load_openloop_sim_policy)
                                .add("flop_roll", load_flop_roll_sim_policy);
  return kinds;
}

}  // namespace

sim::geometry::Vec3 goal_of(const std::string& text) {
  const auto comma = text.find(',');
  const auto x = finite_number(text.substr(0, comma));
  const auto y = comma == std::string::npos ? std::nullopt : finite_number(text.substr(comma + 1));
  if (!x || !y) {
    throw sim::config::ConfigError("--goal '" + text +
                                   "': use X,Y in metres, finite numbers (e.g. --goal 20,0)");
  }
  return sim::geometry::Vec3{*x, *y, 0.0};
}

std::unique_ptr<SimPolicy> load_sim_policy(const std::string& file,
                                           const SimPolicyOptions& options) {
  if (file.empty()) {
    if (!options.goals.empty()) throw sim::config::ConfigError("--goal needs a flop_roll --policy");
    return nullptr;
  }
  return policy_kinds().find(coordination::locomotion::flop_roll::policy_kind(file), file)(file,
                                                                                           options);
}

void check_fits(const std::string& file, std::size_t robot, const std::function<void()>& check) {
  try {
    check();
  } catch (const std::invalid_argument& error) {
    throw sim::config::ConfigError(file + ": robot " + std::to_string(robot) + ": " + error.what());
  }
}

}  // namespace icosa::apps::cli
