#pragma once

// Which locations of the location map (eq. 6.2) an agent's reward may look at: a set of
// location indices kept as a bitset. The information attached to a location is which other
// agents are there; the agent itself is always known. Also the set type of a RIS table.

#include <cstddef>
#include <cstdint>
#include <random>
#include <vector>

namespace icosa::coordination::rewards {

class InformationMask {
 public:
  InformationMask() = default;
  explicit InformationMask(std::size_t locations, bool visible = false);

  // Exactly round(fraction * locations) locations, drawn uniformly without replacement.
  static InformationMask random(std::size_t locations, double fraction, std::mt19937_64& rng);

  std::size_t size() const { return size_; }
  bool visible(std::size_t location) const {
    return (words_[location >> 6] >> (location & 63)) & 1u;
  }
  void set(std::size_t location, bool visible = true);
  std::size_t visible_count() const;
  // |visible| / |L| (0 for an empty map).
  double fraction() const;
  std::vector<std::size_t> visible_locations() const;

  bool operator==(const InformationMask& other) const = default;

 private:
  std::size_t size_ = 0;
  std::vector<std::uint64_t> words_;
};

}  // namespace icosa::coordination::rewards
