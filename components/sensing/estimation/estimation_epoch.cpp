#include "components/sensing/estimation/estimation_epoch.hpp"

#include <algorithm>

namespace icosa::components::sensing::estimation {
namespace {

// Sorted by end cap, so the arrival order within an epoch changes nothing; a repeat of an
// end cap's sample is ignored.
template <class Sample>
void insert_once(std::vector<Sample>& samples, const Sample& sample) {
  const auto at =
      std::lower_bound(samples.begin(), samples.end(), sample.end_cap,
                       [](const Sample& s, std::uint32_t cap) { return s.end_cap < cap; });
  if (at != samples.end() && at->end_cap == sample.end_cap) return;
  samples.insert(at, sample);
}

}  // namespace

Epoch* EpochBuffer::epoch_at(double time_s) {
  if (time_s <= committed_s_) {
    ++dropped_late_;
    return nullptr;
  }
  Epoch& epoch = epochs_[time_s];
  epoch.time_s = time_s;
  return &epoch;
}

void EpochBuffer::add(const sim::sensors::EndCapSample& sample) {
  if (Epoch* epoch = epoch_at(sample.time_s)) insert_once(epoch->end_caps, sample);
}

void EpochBuffer::add(const sim::sensors::BeaconRangeSample& sample) {
  if (Epoch* epoch = epoch_at(sample.time_s)) insert_once(epoch->ranges, sample);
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
