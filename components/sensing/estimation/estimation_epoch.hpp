#pragma once

#include <map>
#include <vector>

#include "sim/sensors/end_cap_sample.hpp"

// Samples grouped by the instant they were measured (all end caps sample together at 100 Hz),
// whatever order and delay they arrive in, so the filters see them in measurement order.
namespace icosa::components::sensing::estimation {

struct Epoch {
  double time_s = 0.0;
  std::vector<sim::sensors::EndCapSample> end_caps;  // by end cap, one each
  std::vector<sim::sensors::BeaconRangeSample> ranges;
};

class EpochBuffer {
 public:
  // Samples measured at or before the committed time are too late and are dropped.
  void add(const sim::sensors::EndCapSample& sample);
  void add(const sim::sensors::BeaconRangeSample& sample);
  // The epochs measured up to time_s, oldest first, removed from the buffer; later samples
  // from before time_s will be dropped.
  std::vector<Epoch> take_until(double time_s);
  // The same, left in the buffer.
  std::vector<Epoch> peek_until(double time_s) const;
  long dropped_late() const { return dropped_late_; }

 private:
  // The epoch of samples measured at time_s; nullptr (counted as late) once it is committed.
  Epoch* epoch_at(double time_s);
  std::map<double, Epoch> epochs_;
  double committed_s_ = -1e300;
  long dropped_late_ = 0;
};

}  // namespace icosa::components::sensing::estimation
