#include "coordination/experiments/run_seed.hpp"

namespace icosa::coordination::experiments {
std::uint64_t fnv1a64(std::string_view text) {
  std::uint64_t hash = 0xCBF29CE484222325ull;
  for (const char c : text) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 0x100000001B3ull;
  }
  return hash;
}

std::uint64_t derive_run_seed(std::uint64_t experiment_seed, std::string_view variant,
                              int run_index) {
  std::uint64_t h = splitmix64(experiment_seed);
  h = splitmix64(h ^ fnv1a64(variant));
  return splitmix64(h ^ static_cast<std::uint64_t>(static_cast<std::int64_t>(run_index)));
}

}  // namespace icosa::coordination::experiments
