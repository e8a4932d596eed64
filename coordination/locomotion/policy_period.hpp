#pragma once

// The periods a locomotion policy file may give (period_s, control_period_s): each is what a
// controller divides sim time by (in nanoseconds: flop_roll_locomotion, openloop_locomotion),
// so a period of 1e-10 s (0 ns) would divide by zero and a huge one overflow the clock.

#include <string>

#include "sim/config/yaml_field.hpp"

namespace icosa::coordination::locomotion {

inline constexpr double kMinPolicyPeriodS = 1e-4;  // a tenth of a millisecond
inline constexpr double kMaxPolicyPeriodS = 1e4;   // close to three hours

// The period in `field`, in seconds; a ConfigError naming file, line and field unless it lies
// in [kMinPolicyPeriodS, kMaxPolicyPeriodS].
inline double read_policy_period(const sim::config::YamlField& field) {
  const double period_s = field.as<double>();
  if (!(period_s >= kMinPolicyPeriodS && period_s <= kMaxPolicyPeriodS)) {
    field.fail("must lie in [0.0001, 10000] s, got " + std::to_string(period_s) + " s");
  }
  return period_s;
}

}  // namespace icosa::coordination::locomotion
