#include "coordination/learners/tile_coder.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <random>
#include <set>
#include <stdexcept>
#include <vector>

namespace icosa::coordination::learners {
namespace {

// Variable 0 over [0, 11] has tiles of width 1; variable 1 over [0, 1] of width 1/11.
TileCoder two_variable(TilingMode mode) {
  return TileCoder({{0.0, 11.0}, {0.0, 1.0}}, 11, 4, mode);
}

TEST(TileCoder, CountsOfFeaturesAndActiveFeatures) {
  const TileCoder joint = two_variable(TilingMode::joint);
  EXPECT_EQ(joint.feature_count(), 4u * 12u * 12u);
  EXPECT_EQ(joint.active_count(), 4u);
  const TileCoder split = two_variable(TilingMode::per_variable);
  EXPECT_EQ(split.feature_count(), 4u * 2u * 12u);
  EXPECT_EQ(split.active_count(), 8u);
  // The HELM task state (3 variables, joint) and the flat state (8 variables, per variable).
  EXPECT_EQ(TileCoder(std::vector<TileVariable>(3)).feature_count(), 4u * 12u * 12u * 12u);
  const TileCoder flat(std::vector<TileVariable>(8), 11, 4, TilingMode::per_variable);
  EXPECT_EQ(flat.feature_count(), 4u * 8u * 12u);
  EXPECT_EQ(flat.active_count(), 32u);
}

TEST(TileCoder, TileOfHandPickedValuesFollowsTheTilingOffsets) {
  const TileCoder coder = two_variable(TilingMode::joint);
  // 3.3 tiles from min; tiling t adds t/4 of a tile: 3.3, 3.55, 3.8, 4.05.
  EXPECT_EQ(coder.tile_index(0, 0, 3.3), 3);
  EXPECT_EQ(coder.tile_index(0, 1, 3.3), 3);
  EXPECT_EQ(coder.tile_index(0, 2, 3.3), 3);
  EXPECT_EQ(coder.tile_index(0, 3, 3.3), 4);
  // 0.5 of [0, 1] is 5.5 tiles: 5.5, 5.75, 6.0, 6.25.
  EXPECT_EQ(coder.tile_index(1, 0, 0.5), 5);
  EXPECT_EQ(coder.tile_index(1, 1, 0.5), 5);
  EXPECT_EQ(coder.tile_index(1, 2, 0.5), 6);
  EXPECT_EQ(coder.tile_index(1, 3, 0.5), 6);
  // The ends and values outside the range are clamped: min is tile 0 of tiling 0, max is the
  // last tile of tiling 0 (10) and the extra tile (11) of the most shifted tiling.
  EXPECT_EQ(coder.tile_index(0, 0, 0.0), 0);
  EXPECT_EQ(coder.tile_index(0, 0, -5.0), 0);
  EXPECT_EQ(coder.tile_index(0, 0, 11.0), 10);
  EXPECT_EQ(coder.tile_index(0, 3, 11.0), 11);
  EXPECT_EQ(coder.tile_index(0, 3, 99.0), 11);
}

TEST(TileCoder, JointFeaturesCombineTheTilesOfAllVariables) {
  const TileCoder coder = two_variable(TilingMode::joint);
  std::vector<std::uint32_t> out;
  const std::array<double, 2> state{3.3, 0.5};
  coder.active_features(state, out);
  // feature = t * 144 + k0 + 12 * k1 with the tiles of the test above.
  EXPECT_EQ(out,
            (std::vector<std::uint32_t>{0 + 3 + 60, 144 + 3 + 60, 288 + 3 + 72, 432 + 4 + 72}));
}

TEST(TileCoder, PerVariableFeaturesAreIndependentPerVariable) {
  const TileCoder coder = two_variable(TilingMode::per_variable);
  std::vector<std::uint32_t> out;
  const std::array<double, 2> state{3.3, 0.5};
  coder.active_features(state, out);
  // feature = (t * 2 + variable) * 12 + tile.
  EXPECT_EQ(
      out, (std::vector<std::uint32_t>{3, 12 + 5, 24 + 3, 36 + 5, 48 + 3, 60 + 6, 72 + 4, 84 + 6}));
  // Changing variable 1 leaves every feature of variable 0 as it was.
  std::vector<std::uint32_t> moved;
  const std::array<double, 2> other{3.3, 0.95};
  coder.active_features(other, moved);
  for (std::size_t k = 0; k < out.size(); k += 2) EXPECT_EQ(out[k], moved[k]);
}

TEST(TileCoder, NearbyStatesShareTilesAndDistantOnesShareNone) {
  const TileCoder coder({{0.0, 11.0}}, 11, 4);
  std::vector<std::uint32_t> a, b;
  auto shared = [&](double x, double y) {
    coder.active_features(std::array<double, 1>{x}, a);
    coder.active_features(std::array<double, 1>{y}, b);
    int count = 0;
    for (std::size_t t = 0; t < a.size(); ++t) count += a[t] == b[t] ? 1 : 0;
    return count;
  };
  // A quarter of a tile apart: exactly one tiling has a boundary in between.
  EXPECT_EQ(shared(3.1, 3.35), 3);
  EXPECT_EQ(shared(3.1, 3.6), 2);
  EXPECT_EQ(shared(3.1, 3.1), 4);
  EXPECT_EQ(shared(3.1, 4.2), 0);
}

TEST(TileCoder, FeaturesAreInRangeAndOnePerTilingOnRandomStates) {
  const TileCoder coder({{-3.14, 3.14}, {0.0, 1.0}, {0.0, 4.0}}, 11, 4);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-5.0, 5.0);
  std::vector<std::uint32_t> out;
  const std::size_t per_tiling = coder.feature_count() / 4;
  for (int i = 0; i < 1000; ++i) {
    const std::array<double, 3> state{u(rng), u(rng), u(rng)};
    coder.active_features(state, out);
    ASSERT_EQ(out.size(), 4u);
    for (std::size_t t = 0; t < 4; ++t) {
      ASSERT_GE(out[t], t * per_tiling);
      ASSERT_LT(out[t], (t + 1) * per_tiling);
    }
  }
}

TEST(TileCoder, RejectsBadShapesAndTooLargeJointTilings) {
  EXPECT_THROW(TileCoder({}), std::invalid_argument);
  EXPECT_THROW(TileCoder({{1.0, 1.0}}), std::invalid_argument);
  EXPECT_THROW(TileCoder({{0.0, 1.0}}, 0, 4), std::invalid_argument);
  EXPECT_THROW(TileCoder(std::vector<TileVariable>(8)), std::invalid_argument);
  const TileCoder coder({{0.0, 1.0}, {0.0, 1.0}});
  std::vector<std::uint32_t> out;
  EXPECT_THROW(coder.active_features(std::array<double, 1>{0.5}, out), std::invalid_argument);
}

TEST(TileCoder, JsonRoundTripKeepsTheCoding) {
  const TileCoder coder({{-3.0, 3.0}, {0.0, 2.5}}, 7, 3, TilingMode::per_variable);
  const TileCoder back = TileCoder::from_json(nlohmann::json::parse(coder.to_json().dump()));
  EXPECT_EQ(back.feature_count(), coder.feature_count());
  EXPECT_EQ(back.mode(), TilingMode::per_variable);
  std::vector<std::uint32_t> a, b;
  const std::array<double, 2> state{1.234, 0.77};
  coder.active_features(state, a);
  back.active_features(state, b);
  EXPECT_EQ(a, b);
  EXPECT_THROW(TileCoder::from_json(nlohmann::json{{"tiles", 3}}), std::invalid_argument);
}

}  // namespace
}  // namespace icosa::coordination::learners
