#include "components/sensing/estimation/estimation_epoch.hpp"

#include <algorithm>

namespace icosa::components::sensing::estimation {

void EpochBuffer::add(const sim::sensors::EndCapSample& sample) {
  if (sample.time_s <= committed_s_) {
    ++dropped_late_;
    return;
  }
  Epoch& epoch = epochs_[sample.time_s];
  epoch.time_s = sample.time_s;
  // Sorted by end cap, so the arrival order within an epoch changes nothing; a repeat of an
  // end cap's sample is ignored.
  const auto at = std::lower_bound(
      epoch.end_caps.begin(), epoch.end_caps.end(), sample.end_cap,
      [](const sim::sensors::EndCapSample& s, std::uint32_t cap) { return s.end_cap < cap; });
  if (at != epoch.end_caps.end() && at->end_cap == sample.end_cap) return;
  epoch.end_caps.insert(at, sample);
}

void EpochBuffer::add(const sim::sensors::BeaconRangeSample& sample) {
  if (sample.time_s <= committed_s_) {
    ++dropped_late_;
    return;
  }
  Epoch& epoch = epochs_[sample.time_s];
  epoch.time_s = sample.time_s;
  const auto at = std::lower_bound(
      epoch.ranges.begin(), epoch.ranges.end(), sample.end_cap,
      [](const sim::sensors::BeaconRangeSample& s, std::uint32_t cap) { return s.end_cap < cap; });
  if (at != epoch.ranges.end() && at->end_cap == sample.end_cap) return;
  epoch.ranges.insert(at, sample);
}

std::vector<Epoch> EpochBuffer::take_until(double time_s) {
  std::vector<Epoch> out = peek_until(time_s);
  epochs_.erase(epochs_.begin(), epochs_.upper_bound(time_s));
  committed_s_ = std::max(committed_s_, time_s);
  return out;
}

std::vector<Epoch> EpochBuffer::peek_until(double time_s) const {
  std::vector<Epoch> out;
  for (auto it = epochs_.begin(); it != epochs_.end() && it->first <= time_s; ++it) {
    out.push_back(it->second);
  }
  return out;
}

}  // namespace icosa::components::sensing::estimation
