#pragma once

#include <cstdint>
#include <vector>

#include "coordination/coevolution/coevolution.hpp"

// What a team's episode draws at random, from the run's seed and the team itself (a hash of
// its genes): every backend, rank count and resume gives an episode the same draws without
// passing episode numbers around, and the draws are uniform over a learning run.
namespace icosa::coordination::locomotion {

// The hash the draws come from.
std::uint64_t team_hash(const std::vector<const coevolution::Genome*>& team, std::uint64_t seed);
// The angle (radians, 0-2 pi) of the goal direction a flop-and-roll episode draws.
double goal_angle_of(const std::vector<const coevolution::Genome*>& team, std::uint64_t seed);
// The seed of the hills map an episode on fresh terrain draws (independent of the goal).
std::uint64_t terrain_seed_of(const std::vector<const coevolution::Genome*>& team,
                              std::uint64_t seed);

}  // namespace icosa::coordination::locomotion
