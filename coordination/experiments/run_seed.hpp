#pragma once

#include <cstdint>
#include <string_view>

namespace icosa::coordination::experiments {

// The seed of run `run_index` of `variant`: a fixed mix (splitmix64 over FNV-1a of the
// variant name) of the experiment seed, the variant and the index. The same on every
// machine and build, and different for every (variant, run) pair.
std::uint64_t derive_run_seed(std::uint64_t experiment_seed, std::string_view variant,
                              int run_index);

// splitmix64's finaliser: a well-mixed 64-bit value of x (decorrelated sub-seeds).
std::uint64_t splitmix64(std::uint64_t x);

// FNV-1a, 64 bit: a stable hash of text (fingerprints, seeds).
std::uint64_t fnv1a64(std::string_view text);

}  // namespace icosa::coordination::experiments
