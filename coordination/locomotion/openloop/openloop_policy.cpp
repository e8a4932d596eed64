#include "coordination/locomotion/openloop/openloop_policy.hpp"

#include <sstream>
#include <stdexcept>
#include <string>

#include "coordination/locomotion/file_kind.hpp"
#include "coordination/locomotion/flow_list.hpp"
#include "coordination/locomotion/policy_period.hpp"
#include "sim/config/yaml_field.hpp"

namespace icosa::coordination::locomotion::openloop {

OpenLoopPolicy load_openloop_policy(const std::filesystem::path& file) {
  const PolicyYaml yaml = read_policy_yaml(
      file, "openloop",
      {"kind", "model", "period_s", "control_period_s", "episode_score_m", "signals"});
  const sim::config::YamlField& root = yaml.root;
  OpenLoopPolicy policy;
  policy.model = yaml.model;
  const sim::config::YamlField period = root.child("period_s");
  if (!period.defined()) period.fail("period_s is required");
  policy.period_s = read_policy_period(period);
  if (const auto control = root.child("control_period_s"); control.defined()) {
    policy.control_period_s = read_policy_period(control);
  }
  if (const auto score = root.child("episode_score_m"); score.defined()) {
    policy.episode_score_m = score.as<double>();
  }
  const sim::config::YamlField signals = root.child("signals");
  if (!signals.defined()) signals.fail("signals are required (one list per muscle)");
  signals.expect_sequence();
  for (std::size_t m = 0; m < signals.size(); ++m) {
    const sim::config::YamlField item = signals.item(m);
    PeriodicSignal signal{policy.period_s, item.as<std::vector<double>>(), 0.0};
    if (signal.preferred_m.empty()) item.fail("a signal needs at least one preferred length");
    policy.signals.push_back(std::move(signal));
  }
  return policy;
}

void check_policy_fits(const OpenLoopPolicy& policy, const sim::model::TensegrityModel& model) {
  if (policy.signals.size() != model.muscles.size()) {
    throw std::invalid_argument(std::to_string(policy.signals.size()) + " signals for " +
                                std::to_string(model.muscles.size()) + " muscles");
  }
  for (const auto& signal : policy.signals) {
    validate(signal, model.motor.min_rest_length_m, model.motor.max_rest_length_m);
  }
}

std::string policy_text(const OpenLoopPolicy& policy) {
  std::ostringstream out;
  out.precision(17);
  out << "# An open-loop rolling policy (docs/locomotion.md): one periodic signal per muscle,\n"
         "# the preferred rest length of each of its sub-intervals, in metres.\n"
      << "kind: openloop\nmodel: " << policy.model << "\nperiod_s: " << policy.period_s
      << "\ncontrol_period_s: " << policy.control_period_s
      << "\nepisode_score_m: " << policy.episode_score_m << "\nsignals:\n";
  for (const PeriodicSignal& signal : policy.signals) {
    out << "  - ";
    write_flow_list(out, signal.preferred_m);
    out << '\n';
  }
  return out.str();
}

}  // namespace icosa::coordination::locomotion::openloop
