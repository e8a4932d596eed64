#include "coordination/locomotion/flop_roll/flop_roll_policy.hpp"

#include <sstream>
#include <stdexcept>

#include "coordination/locomotion/file_kind.hpp"
#include "coordination/locomotion/flow_list.hpp"
#include "coordination/locomotion/policy_period.hpp"
#include "sim/config/yaml_field.hpp"

namespace icosa::coordination::locomotion::flop_roll {
namespace {
constexpr const char* kStateKeys[2] = {"equilateral", "isosceles"};
}

std::string policy_kind(const std::filesystem::path& file) {
  return kind_of_file(file, "openloop or flop_roll");
}

FlopRollPolicy load_flop_roll_policy(const std::filesystem::path& file) {
  const PolicyYaml yaml = read_policy_yaml(file, "flop_roll",
                                           {"kind", "model", "control_period_s", "episode_score_m",
                                            "equilateral", "isosceles", "actuated_muscles"});
  const sim::config::YamlField& root = yaml.root;
  FlopRollPolicy policy;
  policy.model = yaml.model;
  if (const auto control = root.child("control_period_s"); control.defined()) {
    policy.control_period_s = read_policy_period(control);
  }
  if (const auto score = root.child("episode_score_m"); score.defined()) {
    policy.episode_score_m = score.as<double>();
  }
  for (int s = 0; s < 2; ++s) {
    const sim::config::YamlField lengths = root.child(kStateKeys[s]);
    if (!lengths.defined()) {
      lengths.fail(std::string(kStateKeys[s]) + " is required (one length per muscle)");
    }
    policy.lengths[s] = lengths.as<std::vector<double>>();
    if (policy.lengths[s].empty()) lengths.fail("needs one length per muscle");
  }
  if (const auto actuated = root.child("actuated_muscles"); actuated.defined()) {
    policy.actuated_muscles = read_actuated_muscles(actuated, 32);
  }
  return policy;
}

std::vector<std::size_t> read_actuated_muscles(const sim::config::YamlField& field,
                                               std::size_t muscles) {
  std::vector<std::size_t> out;
  for (const int m : field.as<std::vector<int>>()) {
    if (m < 0 || static_cast<std::size_t>(m) >= muscles) {
      field.fail("muscle " + std::to_string(m) + " is not one of 0-" + std::to_string(muscles - 1));
    }
    out.push_back(static_cast<std::size_t>(m));
  }
  if (out.empty()) field.fail("at least one muscle must be actuated");
  return out;
}

std::uint32_t actuated_mask(const std::vector<std::size_t>& actuated_muscles, std::size_t muscles) {
  if (actuated_muscles.empty()) return static_cast<std::uint32_t>((1ull << muscles) - 1);
  std::uint32_t mask = 0;
  for (const std::size_t m : actuated_muscles) {
    if (m >= muscles) {
      throw std::invalid_argument("actuated muscle " + std::to_string(m) + " of a robot with " +
                                  std::to_string(muscles) + " muscles");
    }
    mask |= 1u << m;
  }
  return mask;
}

void check_policy_fits(const FlopRollPolicy& policy, const sim::model::TensegrityModel& model) {
  for (int s = 0; s < 2; ++s) {
    const auto& lengths = policy.lengths[s];
    if (lengths.size() != model.muscles.size()) {
      throw std::invalid_argument(std::string(kStateKeys[s]) + ": " +
                                  std::to_string(lengths.size()) + " lengths for " +
                                  std::to_string(model.muscles.size()) + " muscles");
    }
    for (double l : lengths) {
      if (!(l >= model.motor.min_rest_length_m && l <= model.motor.max_rest_length_m)) {
        throw std::invalid_argument(std::string(kStateKeys[s]) + ": length " + std::to_string(l) +
                                    " m outside the motor's " +
                                    std::to_string(model.motor.min_rest_length_m) + "-" +
                                    std::to_string(model.motor.max_rest_length_m) + " m");
      }
    }
  }
  actuated_mask(policy.actuated_muscles, model.muscles.size());  // throws on a stranger
}

std::string policy_text(const FlopRollPolicy& policy) {
  std::ostringstream out;
  out.precision(17);
  out << "# A flop-and-roll policy (docs/locomotion.md): each role's preferred rest length, in\n"
         "# metres, on the canonical equilateral and isosceles states; a muscle plays the role\n"
         "# the model's symmetry gives it in the state the robot is in.\n"
      << "kind: flop_roll\nmodel: " << policy.model
      << "\ncontrol_period_s: " << policy.control_period_s
      << "\nepisode_score_m: " << policy.episode_score_m << '\n';
  for (int s = 0; s < 2; ++s) {
    out << kStateKeys[s] << ": ";
    write_flow_list(out, policy.lengths[s]);
    out << '\n';
  }
  if (!policy.actuated_muscles.empty()) {
    out << "actuated_muscles: ";
    write_flow_list(out, policy.actuated_muscles);
    out << '\n';
  }
  return out.str();
}

}  // namespace icosa::coordination::locomotion::flop_roll
