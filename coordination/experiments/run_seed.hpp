#pragma once

#include <cstdint>
#include <string_view>

#include "sim/config/seed_mix.hpp"

namespace icosa::coordination::experiments {

// The seed of run `run_index` of `variant`: a fixed mix (splitmix64 over FNV-1a of the
// variant name) of the experiment seed, the variant and the index. The same on every
// machine and build, and different for every (variant, run) pair.
std::uint64_t derive_run_seed(std::uint64_t experiment_seed, std::string_view variant,
                              int run_index);

using sim::config::splitmix64;

// FNV-1a, 64 bit: a stable hash of text (fingerprints, seeds).
std::uint64_t fnv1a64(std::string_view text);

}  // namespace icosa::coordination::experiments
