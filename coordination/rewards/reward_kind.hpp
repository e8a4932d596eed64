#pragma once

// Which reward an agent learns from: the global reward G, the local reward L (what the
// agent would get alone) or the difference reward D_i = G(z) - G(z - z_i) (eq. 2.1).

#include <string>

#include "sim/config/yaml_field.hpp"

namespace icosa::coordination::rewards {

enum class RewardKind { global, local, difference };

// "G", "L" or "D"; anything else throws std::invalid_argument.
RewardKind reward_kind_from_string(const std::string& name);
RewardKind parse_reward_kind(const sim::config::YamlField& field);
std::string to_string(RewardKind kind);

}  // namespace icosa::coordination::rewards
