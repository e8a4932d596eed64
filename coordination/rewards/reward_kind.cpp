#include "coordination/rewards/reward_kind.hpp"

#include <stdexcept>

namespace icosa::coordination {

RewardKind reward_kind_from_string(const std::string& name) {
  if (name == "G") return RewardKind::global;
  if (name == "L") return RewardKind::local;
  if (name == "D") return RewardKind::difference;
  throw std::invalid_argument("unknown reward '" + name + "': use G, L or D");
}

RewardKind parse_reward_kind(const config::YamlField& field) {
  try {
    return reward_kind_from_string(field.as<std::string>());
  } catch (const std::invalid_argument& error) {
    field.fail(error.what());
  }
}

std::string to_string(RewardKind kind) {
  switch (kind) {
    case RewardKind::global:
      return "G";
    case RewardKind::local:
      return "L";
    case RewardKind::difference:
      return "D";
  }
  return "?";
}

}  // namespace icosa::coordination
