#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "coordination/locomotion/openloop/periodic_signal.hpp"
#include "sim/model/tensegrity_model.hpp"

// An open-loop rolling policy as a file (what `icosa learn roll` writes as best_policy.yaml):
//   kind: openloop
//   model: superball-openloop          the model it was learned on (preset or file)
//   period_s: 4
//   control_period_s: 0.1              optional (0.1): targets change every control period
//   episode_score_m: 31.2              optional: what it scored while learning
//   signals:                           one per muscle, in the model's muscle order:
//     - [0.92, 0.78, 0.94, 0.84, 0.92] its preferred rest length per sub-interval, metres
namespace icosa::coordination::locomotion::openloop {

struct OpenLoopPolicy {
  std::string model;
  double period_s = 4.0;
  double control_period_s = 0.1;
  double episode_score_m = 0.0;
  std::vector<PeriodicSignal> signals;  // one per muscle
};

// Reads a policy file; every problem is a sim::config::ConfigError naming file, line and field.
OpenLoopPolicy load_openloop_policy(const std::filesystem::path& file);
// Throws std::invalid_argument unless the policy has one signal per muscle of `model`, each
// within its motor's range.
void check_policy_fits(const OpenLoopPolicy& policy, const sim::model::TensegrityModel& model);

// The file's text (17 significant digits: reading it back gives the same numbers).
std::string policy_text(const OpenLoopPolicy& policy);

}  // namespace icosa::coordination::locomotion::openloop
