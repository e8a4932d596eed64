#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <span>
#include <type_traits>
#include <vector>

namespace icosa::coordination::learners {

// The range one state variable is tiled over; values outside are clamped into it.
struct TileVariable {
  double min = 0.0, max = 1.0;
};

// How the variables share tilings (Sutton & Barto, ch. 9.5.4):
//  - joint: every tiling covers all variables at once (one active tile per tiling, feature
//    count tilings * (tiles+1)^n). Captures interactions between variables; used for the
//    3-variable HELM task state (4 * 12^3 = 6912 features).
//  - per_variable: every variable has its own independent tilings (one active tile per
//    variable and tiling, feature count tilings * n * (tiles+1)); Q is then a sum of one
//    function per variable. Used for the 8-variable flat quadrant state, where a joint
//    tiling would need 4 * 12^8 (1.7e9) features.
enum class TilingMode { joint, per_variable };

// Tile coding of a continuous state: each variable's range is cut into `tiles` tiles of
// width w = (max - min) / tiles, and there are `tilings` such grids, tiling t shifted by
// t / tilings of a tile toward the lower end (so tiling t's tile k along a variable covers
// [min + (k - t/tilings) w, min + (k + 1 - t/tilings) w)). A shifted tiling needs one tile
// more to cover the whole range, so every tiling has tiles + 1 tiles along each variable.
// Defaults: 11 tiles and 4 tilings per variable (dissertation section 6.2.2).
class TileCoder {
 public:
  // Throws std::invalid_argument for no variables (or more than kMaxVariables), an empty
  // range (max <= min), tiles or tilings < 1, or a joint tiling with more than 2^28 features.
  static constexpr std::size_t kMaxVariables = 32;
  TileCoder(std::vector<TileVariable> variables, int tiles = 11, int tilings = 4,
            TilingMode mode = TilingMode::joint);

  std::size_t feature_count() const { return feature_count_; }
  // Active features per state: tilings (joint) or tilings * variables (per_variable).
  std::size_t active_count() const { return active_count_; }
  std::size_t variable_count() const { return variables_.size(); }
  const std::vector<TileVariable>& variables() const { return variables_; }
  int tiles() const { return tiles_; }
  int tilings() const { return tilings_; }
  TilingMode mode() const { return mode_; }

  // The active_count() feature indices of `state` (one value per variable), in tiling order
  // (per_variable: tiling-major, then variable). Clears `out` first; no allocation once
  // `out` has the capacity.
  void active_features(std::span<const double> state, std::vector<std::uint32_t>& out) const;
  // The same into a caller's buffer of exactly active_count() entries.
  void active_features(std::span<const double> state, std::span<std::uint32_t> out) const;

  // The same for a state of N variables known at compile time (N == variable_count(), not
  // checked), inlined for the learners' inner loops; out has active_count() entries.
  template <std::size_t N>
  void active_features_fixed(const std::array<double, N>& state, std::uint32_t* out) const;

  // The tile of `value` along variable `variable` in tiling `tiling`, in [0, tiles].
  int tile_index(std::size_t variable, int tiling, double value) const;

  nlohmann::json to_json() const;
  // Throws std::invalid_argument on a malformed object.
  static TileCoder from_json(const nlohmann::json& json);

 private:
  // Position of `value` in tile widths from `variable`'s min, clamped into [0, tiles).
  double tile_position(std::size_t variable, double value) const {
    const double u = (value - variables_[variable].min) * inverse_width_[variable];
    if (!(u >= 0.0)) return 0.0;  // also NaN
    return u > top_below_ ? top_below_ : u;
  }
  // The active features of the tile positions `u` of `n` variables into `out`; `n` is a
  // std::integral_constant where the count is known at compile time (the inlined path).
  template <class Positions, class Count>
  void features_at(const Positions& u, Count n, std::uint32_t* out) const;

  std::vector<TileVariable> variables_;
  std::vector<double> inverse_width_;  // tiles / (max - min) per variable
  std::vector<double> offsets_;        // t / tilings per tiling
  std::vector<std::size_t> strides_;   // joint: (tiles + 1)^i per variable
  double top_below_ = 0.0;             // the largest double below `tiles`
  int tiles_;
  int tilings_;
  TilingMode mode_;
  std::size_t feature_count_ = 0;
  std::size_t active_count_ = 0;
};

const char* to_string(TilingMode mode);

template <class Positions, class Count>
void TileCoder::features_at(const Positions& u, Count n, std::uint32_t* out) const {
  const std::size_t tilings = static_cast<std::size_t>(tilings_);
  const auto tile = [&](std::size_t i, std::size_t t) {
    const int k = static_cast<int>(u[i] + offsets_[t]);
    return static_cast<std::size_t>(k < tiles_ ? k : tiles_);
  };
  if (mode_ == TilingMode::joint) {
    const std::size_t per_tiling = feature_count_ / tilings;
    for (std::size_t t = 0; t < tilings; ++t) {
      std::size_t index = t * per_tiling;
      for (std::size_t i = 0; i < n; ++i) index += tile(i, t) * strides_[i];
      out[t] = static_cast<std::uint32_t>(index);
    }
  } else {
    const std::size_t side = static_cast<std::size_t>(tiles_) + 1;
    for (std::size_t t = 0, k = 0; t < tilings; ++t) {
      for (std::size_t i = 0; i < n; ++i, ++k) {
        out[k] = static_cast<std::uint32_t>((t * n + i) * side + tile(i, t));
      }
    }
  }
}

template <std::size_t N>
void TileCoder::active_features_fixed(const std::array<double, N>& state,
                                      std::uint32_t* out) const {
  std::array<double, N> u;
  for (std::size_t i = 0; i < N; ++i) u[i] = tile_position(i, state[i]);
  features_at(u, std::integral_constant<std::size_t, N>{}, out);
}

}  // namespace icosa::coordination::learners
