#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "sim/config/yaml_field.hpp"
#include "sim/model/tensegrity_model.hpp"

// A flop-and-roll policy as a file (what `icosa learn roll` writes for kind flop_roll):
//   kind: flop_roll
//   model: superball-openloop     the model it was learned on (preset or file)
//   control_period_s: 0.1         optional (0.1): how often the controller looks at its state
//   episode_score_m: 61.2         optional: what it scored while learning (toward the goal)
//   equilateral: [24 lengths]     each role's preferred rest length on the canonical
//   isosceles: [24 lengths]       equilateral / isosceles state, in the model's muscle order
//   actuated_muscles: [0, 5, ...]  optional (all): the muscles with a motor; the others are
//                                  passive, held at the rest length they start with
// (docs/locomotion.md says which states are canonical and how a muscle picks its role).
namespace icosa::coordination::locomotion::flop_roll {

struct FlopRollPolicy {
  std::string model;
  double control_period_s = 0.1;
  double episode_score_m = 0.0;
  std::array<std::vector<double>, 2> lengths;  // [0] equilateral, [1] isosceles
  std::vector<std::size_t> actuated_muscles;   // empty: every muscle
};

// An actuated_muscles list: indices below `muscles`, at least one (a ConfigError otherwise).
std::vector<std::size_t> read_actuated_muscles(const sim::config::YamlField& field,
                                               std::size_t muscles);

// The motor-command mask of the muscles a policy actuates on a robot of `muscles` muscles.
std::uint32_t actuated_mask(const std::vector<std::size_t>& actuated_muscles, std::size_t muscles);

// Reads a policy file; every problem is a sim::config::ConfigError naming file, line and field.
FlopRollPolicy load_flop_roll_policy(const std::filesystem::path& file);
// Throws std::invalid_argument unless both states have one length per muscle of `model`,
// each within its motor's range.
void check_policy_fits(const FlopRollPolicy& policy, const sim::model::TensegrityModel& model);
// The file's text (17 significant digits: reading it back gives the same numbers).
std::string policy_text(const FlopRollPolicy& policy);

// The `kind` of a policy file (openloop, flop_roll), for commands that play either.
std::string policy_kind(const std::filesystem::path& file);

}  // namespace icosa::coordination::locomotion::flop_roll
