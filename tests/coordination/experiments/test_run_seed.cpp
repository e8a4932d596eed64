// Run seeds: stable across builds (fixed values), different for every (variant, run).
#include "coordination/experiments/run_seed.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace icosa::coordination::experiments {
namespace {

TEST(RunSeed, SameInputsSameSeed) {
  EXPECT_EQ(derive_run_seed(1, "helm-D", 3), derive_run_seed(1, "helm-D", 3));
}

TEST(RunSeed, StableAcrossBuildsAndMachines) {
  // Pinned values: changing the derivation would silently change every published result.
  EXPECT_EQ(fnv1a64(""), 0xCBF29CE484222325ull);
  EXPECT_EQ(fnv1a64("a"), 0xAF63DC4C8601EC8Cull);  // the FNV-1a reference value
  EXPECT_EQ(derive_run_seed(1, "helm-D", 0), 0x734E9410B0580470ull);
}

TEST(RunSeed, DiffersPerRunVariantAndExperimentSeed) {
  std::set<std::uint64_t> seeds;
  for (const char* variant : {"flat-G", "flat-D", "helm-D", "helm-L"}) {
    for (int run = 0; run < 50; ++run) {
      seeds.insert(derive_run_seed(1, variant, run));
      seeds.insert(derive_run_seed(2, variant, run));
    }
  }
  EXPECT_EQ(seeds.size(), 4u * 50u * 2u);
}

TEST(RunSeed, NeighbouringRunsAreNotCorrelatedBitwise) {
  // A good mix flips about half of the bits between neighbouring run indices.
  int flipped = 0;
  for (int run = 0; run < 64; ++run) {
    flipped +=
        __builtin_popcountll(derive_run_seed(7, "v", run) ^ derive_run_seed(7, "v", run + 1));
  }
  EXPECT_GT(flipped, 64 * 24);
  EXPECT_LT(flipped, 64 * 40);
}

}  // namespace
}  // namespace icosa::coordination::experiments
