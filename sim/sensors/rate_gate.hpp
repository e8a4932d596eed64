#pragma once

namespace icosa::sim::sensors {

// Fires once per period of sim time: at the first call when `at_start`, then at the first call
// at or after each period's end (a part per billion early counts: sim times are sums of steps).
class RateGate {
 public:
  RateGate(double rate_hz, bool at_start) : period_(1.0 / rate_hz), at_start_(at_start) {}
  bool due(double time_s) {
    if (!started_) {
      started_ = true;
      next_ = time_s + period_;
      return at_start_;
    }
    if (time_s < next_ - 1e-9 * period_) return false;
    next_ += period_;
    if (next_ <= time_s) next_ = time_s + period_;  // the caller skipped periods: no burst
    return true;
  }

 private:
  double period_;
  bool at_start_;
  bool started_ = false;
  double next_ = 0.0;
};

}  // namespace icosa::sim::sensors
