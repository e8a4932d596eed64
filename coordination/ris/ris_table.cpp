#include "coordination/ris/ris_table.hpp"

#include <cmath>
#include <stdexcept>

namespace icosa::coordination::ris {

rewards::InformationMask discover_ris(std::size_t locations, const EffectFunction& effect,
                                      std::size_t loc1, double tolerance) {
  rewards::InformationMask ris(locations);
  for (std::size_t loc2 = 0; loc2 < locations; ++loc2) {
    if (std::abs(effect(loc1, loc2)) > tolerance) ris.set(loc2);
  }
  return ris;
}

RisTable::RisTable(std::size_t locations, EffectFunction effect, double tolerance)
    : locations_(locations), effect_(std::move(effect)), tolerance_(tolerance), table_(locations) {
  if (!effect_) throw std::invalid_argument("RisTable: needs an effect function");
}

const rewards::InformationMask& RisTable::of(std::size_t loc1) const {
  if (loc1 >= locations_) throw std::out_of_range("RisTable: location out of range");
  std::lock_guard lock(*mutex_);
  auto& entry = table_[loc1];
  if (!entry) entry = discover_ris(locations_, effect_, loc1, tolerance_);
  return *entry;
}

void RisTable::discover_all() const {
  for (std::size_t loc1 = 0; loc1 < locations_; ++loc1) of(loc1);
}

std::size_t RisTable::discovered() const {
  std::lock_guard lock(*mutex_);
  std::size_t count = 0;
  for (const auto& entry : table_) count += entry ? 1 : 0;
  return count;
}

std::size_t RisTable::evaluations() const { return discovered() * locations_; }

}  // namespace icosa::coordination::ris
