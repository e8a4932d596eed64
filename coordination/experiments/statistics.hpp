#pragma once

#include <cstddef>
#include <span>

namespace icosa::coordination::experiments {

// The mean of a sample and its standard error s / sqrt(n), with s the sample standard
// deviation (n - 1 in the denominator). Non-finite values are left out (n counts the
// rest); the standard error is 0 when n < 2 and the mean is NaN when n == 0.
struct Estimate {
  double mean = 0.0;
  double standard_error = 0.0;
  std::size_t n = 0;
};

Estimate estimate_mean(std::span<const double> values);

}  // namespace icosa::coordination::experiments
