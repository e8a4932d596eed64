#include "coordination/locomotion/openloop/openloop_player.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace icosa::coordination::locomotion::openloop {

OpenLoopPlayer::OpenLoopPlayer(std::vector<PeriodicSignal> signals, double control_period_s)
    : signals_(std::move(signals)),
      control_period_s_(control_period_s),
      control_period_ns_(std::llround(control_period_s * 1e9)) {
  if (!(control_period_s > 0.0) || control_period_ns_ <= 0) {
    throw std::invalid_argument("open-loop player: the control period must be positive, got " +
                                std::to_string(control_period_s) + " s");
  }
}

std::vector<double> OpenLoopPlayer::targets_at(long instant) const {
  const double time_s = static_cast<double>(instant) * control_period_s_;
  std::vector<double> targets;
  targets.reserve(signals_.size());
  for (const PeriodicSignal& signal : signals_) targets.push_back(signal.preferred_at(time_s));
  return targets;
}

long OpenLoopPlayer::instant_at(std::int64_t sim_time_ns) const {
  if (sim_time_ns < 0) return -1;
  return static_cast<long>(sim_time_ns / control_period_ns_);
}

}  // namespace icosa::coordination::locomotion::openloop
