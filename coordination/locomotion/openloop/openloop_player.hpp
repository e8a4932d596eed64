#pragma once

#include <cstdint>
#include <vector>

#include "coordination/locomotion/openloop/periodic_signal.hpp"

// Plays one robot's open-loop signals (one per muscle) on a control clock. Targets change
// only at control instants k = 0, 1, 2, ..., at time k * control_period_s; every player
// (the learner's evaluator, `icosa sim --policy`, the DDS locomotion component) takes its
// targets from here, so all of them command the same lengths at the same instants, to the
// last bit (a signal's sub-interval boundaries fall on control instants, where a time
// rounded differently would pick the neighbouring sub-interval).
namespace icosa::coordination::locomotion::openloop {

class OpenLoopPlayer {
 public:
  OpenLoopPlayer(std::vector<PeriodicSignal> signals, double control_period_s);

  double control_period_s() const { return control_period_s_; }
  std::size_t muscles() const { return signals_.size(); }
  // The targets of control instant `instant` (one per muscle).
  std::vector<double> targets_at(long instant) const;
  // The last control instant at or before a sim time given in whole nanoseconds (as the
  // clock topic carries it): exact integer arithmetic, no rounding of seconds.
  long instant_at(std::int64_t sim_time_ns) const;

 private:
  std::vector<PeriodicSignal> signals_;
  double control_period_s_;
  std::int64_t control_period_ns_;
};

}  // namespace icosa::coordination::locomotion::openloop
