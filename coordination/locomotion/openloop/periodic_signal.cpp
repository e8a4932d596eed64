#include "coordination/locomotion/openloop/periodic_signal.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace icosa::coordination::locomotion::openloop {

std::size_t PeriodicSignal::interval_at(double time_s) const {
  const double n = static_cast<double>(preferred_m.size());
  double phase = std::fmod(time_s + phase_s, period_s) / period_s;
  if (phase < 0.0) phase += 1.0;
  // Rounding at a boundary can give n: that instant belongs to the last sub-interval.
  return std::min(preferred_m.size() - 1, static_cast<std::size_t>(phase * n));
}

double PeriodicSignal::preferred_at(double time_s) const {
  return preferred_m[interval_at(time_s)];
}

void validate(const PeriodicSignal& signal, double min_m, double max_m) {
  if (!(signal.period_s > 0.0) || !std::isfinite(signal.period_s)) {
    throw std::invalid_argument("signal: period must be positive, got " +
                                std::to_string(signal.period_s));
  }
  if (signal.preferred_m.empty()) throw std::invalid_argument("signal: no sub-interval");
  for (std::size_t k = 0; k < signal.preferred_m.size(); ++k) {
    const double y = signal.preferred_m[k];
    if (!(y >= min_m && y <= max_m)) {
      throw std::invalid_argument("signal: preferred length " + std::to_string(k) + " (" +
                                  std::to_string(y) + " m) outside the motor's range " +
                                  std::to_string(min_m) + "-" + std::to_string(max_m) + " m");
    }
  }
}

std::vector<double> slewed_rest_lengths(const PeriodicSignal& signal, double start_m,
                                        double speed_m_s, double step_s, double duration_s) {
  std::vector<double> out;
  double rest = start_m;
  const auto steps = static_cast<long>(std::llround(duration_s / step_s));
  const double most = speed_m_s * step_s;
  for (long i = 0; i <= steps; ++i) {
    out.push_back(rest);
    const double target = signal.preferred_at(static_cast<double>(i) * step_s);
    rest += std::clamp(target - rest, -most, most);
  }
  return out;
}

}  // namespace icosa::coordination::locomotion::openloop
