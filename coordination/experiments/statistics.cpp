#include "coordination/experiments/statistics.hpp"

#include <cmath>
#include <limits>

namespace icosa::coordination::experiments {

Estimate estimate_mean(std::span<const double> values) {
  Estimate estimate;
  double sum = 0.0;
  for (const double v : values) {
    if (!std::isfinite(v)) continue;
    sum += v;
    ++estimate.n;
  }
  if (estimate.n == 0) {
    estimate.mean = std::numeric_limits<double>::quiet_NaN();
    return estimate;
  }
  const double n = static_cast<double>(estimate.n);
  estimate.mean = sum / n;
  if (estimate.n < 2) return estimate;
  // Two passes: exact for the sums of squares of curves with large offsets.
  double squares = 0.0;
  for (const double v : values) {
    if (!std::isfinite(v)) continue;
    squares += (v - estimate.mean) * (v - estimate.mean);
  }
  estimate.standard_error = std::sqrt(squares / (n - 1.0)) / std::sqrt(n);
  return estimate;
}

}  // namespace icosa::coordination::experiments
