#include "coordination/rewards/information_mask.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <numeric>

namespace icosa::coordination::rewards {

InformationMask::InformationMask(std::size_t locations, bool visible)
    : size_(locations), words_((locations + 63) / 64, visible ? ~std::uint64_t{0} : 0) {
  if (visible && locations % 64 != 0) words_.back() = (std::uint64_t{1} << (locations % 64)) - 1;
}

InformationMask InformationMask::random(std::size_t locations, double fraction,
                                        std::mt19937_64& rng) {
  InformationMask mask(locations);
  const auto wanted = static_cast<std::size_t>(
      std::llround(std::clamp(fraction, 0.0, 1.0) * static_cast<double>(locations)));
  std::vector<std::size_t> order(locations);
  std::iota(order.begin(), order.end(), 0);
  // Partial Fisher-Yates: the first `wanted` entries are a uniform sample.
  for (std::size_t k = 0; k < wanted; ++k) {
    std::uniform_int_distribution<std::size_t> pick(k, locations - 1);
    std::swap(order[k], order[pick(rng)]);
    mask.set(order[k]);
  }
  return mask;
}

void InformationMask::set(std::size_t location, bool visible) {
  const std::uint64_t bit = std::uint64_t{1} << (location & 63);
  if (visible) {
    words_[location >> 6] |= bit;
  } else {
    words_[location >> 6] &= ~bit;
  }
}

std::size_t InformationMask::visible_count() const {
  std::size_t count = 0;
  for (const std::uint64_t word : words_) count += static_cast<std::size_t>(std::popcount(word));
  return count;
}

double InformationMask::fraction() const {
  return size_ == 0 ? 0.0 : static_cast<double>(visible_count()) / static_cast<double>(size_);
}

std::vector<std::size_t> InformationMask::visible_locations() const {
  std::vector<std::size_t> out;
  for (std::size_t l = 0; l < size_; ++l) {
    if (visible(l)) out.push_back(l);
  }
  return out;
}

}  // namespace icosa::coordination::rewards
