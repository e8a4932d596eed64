#include "coordination/rewards/reward_kind.hpp"

#include <stdexcept>

#include "sim/config/enum_names.hpp"

namespace icosa::coordination::rewards {
namespace {

constexpr sim::config::EnumNames<RewardKind, 3> kRewardNames{
    "reward",
    {{RewardKind::global, "G"}, {RewardKind::local, "L"}, {RewardKind::difference, "D"}},
    {": use ", ", ", " or ", ""}};

}  // namespace

RewardKind reward_kind_from_string(const std::string& name) { return kRewardNames.parse(name); }

RewardKind parse_reward_kind(const sim::config::YamlField& field) {
  try {
    return reward_kind_from_string(field.as<std::string>());
  } catch (const std::invalid_argument& error) {
    field.fail(error.what());
  }
}

std::string to_string(RewardKind kind) { return std::string(kRewardNames.name_of(kind)); }

}  // namespace icosa::coordination::rewards
