#include "coordination/locomotion/team_draws.hpp"

#include <bit>
#include <numbers>

#include "coordination/experiments/run_seed.hpp"

namespace icosa::coordination::locomotion {

std::uint64_t team_hash(const std::vector<const coevolution::Genome*>& team, std::uint64_t seed) {
  std::uint64_t h = experiments::splitmix64(seed);
  for (const coevolution::Genome* genome : team) {
    for (double gene : *genome) h = experiments::splitmix64(h ^ std::bit_cast<std::uint64_t>(gene));
  }
  return h;
}

double goal_angle_of(const std::vector<const coevolution::Genome*>& team, std::uint64_t seed) {
  return 2.0 * std::numbers::pi * static_cast<double>(team_hash(team, seed) >> 11) * 0x1.0p-53;
}

std::uint64_t terrain_seed_of(const std::vector<const coevolution::Genome*>& team,
                              std::uint64_t seed) {
  // A second, independent stream of the same hash ("terrain" in ASCII mixed in).
  return experiments::splitmix64(team_hash(team, seed) ^ 0x7465727261696eULL);
}

}  // namespace icosa::coordination::locomotion
