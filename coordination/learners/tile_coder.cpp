#include "coordination/learners/tile_coder.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

namespace icosa::coordination::learners {

namespace {
constexpr std::size_t kMaxJointFeatures = std::size_t{1} << 28;
}

const char* to_string(TilingMode mode) {
  return mode == TilingMode::joint ? "joint" : "per_variable";
}

TileCoder::TileCoder(std::vector<TileVariable> variables, int tiles, int tilings, TilingMode mode)
    : variables_(std::move(variables)), tiles_(tiles), tilings_(tilings), mode_(mode) {
  if (variables_.empty() || variables_.size() > kMaxVariables) {
    throw std::invalid_argument("tile coder: needs 1 to " + std::to_string(kMaxVariables) +
                                " state variables");
  }
  if (tiles_ < 1 || tilings_ < 1) {
    throw std::invalid_argument("tile coder: tiles and tilings must be at least 1");
  }
  for (std::size_t i = 0; i < variables_.size(); ++i) {
    const TileVariable& v = variables_[i];
    if (!std::isfinite(v.min) || !std::isfinite(v.max) || !(v.max > v.min)) {
      throw std::invalid_argument("tile coder: variable " + std::to_string(i) +
                                  " needs a finite range with max > min");
    }
    inverse_width_.push_back(static_cast<double>(tiles_) / (v.max - v.min));
  }
  top_below_ = std::nextafter(static_cast<double>(tiles_), 0.0);
  for (int t = 0; t < tilings_; ++t) {
    offsets_.push_back(static_cast<double>(t) / static_cast<double>(tilings_));
  }
  const std::size_t side = static_cast<std::size_t>(tiles_) + 1;
  const std::size_t n = variables_.size();
  if (mode_ == TilingMode::joint) {
    std::size_t per_tiling = 1;
    for (std::size_t i = 0; i < n; ++i) {
      strides_.push_back(per_tiling);
      per_tiling *= side;
      if (per_tiling * static_cast<std::size_t>(tilings_) > kMaxJointFeatures) {
        throw std::invalid_argument("tile coder: a joint tiling of " + std::to_string(n) +
                                    " variables with " + std::to_string(tiles_) +
                                    " tiles is too large; use per-variable tilings");
      }
    }
    feature_count_ = per_tiling * static_cast<std::size_t>(tilings_);
    active_count_ = static_cast<std::size_t>(tilings_);
  } else {
    feature_count_ = side * n * static_cast<std::size_t>(tilings_);
    active_count_ = n * static_cast<std::size_t>(tilings_);
  }
}

int TileCoder::tile_index(std::size_t variable, int tiling, double value) const {
  const double u = tile_position(variable, value);
  // Shifted by the tiling's offset (t / tilings of a tile): in [0, tiles + 1).
  return std::min(static_cast<int>(u + offsets_[static_cast<std::size_t>(tiling)]), tiles_);
}

void TileCoder::active_features(std::span<const double> state, std::span<std::uint32_t> out) const {
  const std::size_t n = variables_.size();
  if (state.size() != n || out.size() != active_count_) {
    throw std::invalid_argument("tile coder: state has " + std::to_string(state.size()) +
                                " variables (expected " + std::to_string(n) +
                                ") or the output has the wrong size");
  }
  std::array<double, kMaxVariables> u;
  for (std::size_t i = 0; i < n; ++i) u[i] = tile_position(i, state[i]);
  features_at(u, n, out.data());
}

void TileCoder::active_features(std::span<const double> state,
                                std::vector<std::uint32_t>& out) const {
  out.resize(active_count_);
  active_features(state, std::span<std::uint32_t>(out));
}

nlohmann::json TileCoder::to_json() const {
  nlohmann::json vars = nlohmann::json::array();
  for (const TileVariable& v : variables_) vars.push_back({{"min", v.min}, {"max", v.max}});
  return {
      {"variables", vars}, {"tiles", tiles_}, {"tilings", tilings_}, {"mode", to_string(mode_)}};
}

TileCoder TileCoder::from_json(const nlohmann::json& json) {
  try {
    std::vector<TileVariable> variables;
    for (const auto& v : json.at("variables")) {
      variables.push_back({v.at("min").get<double>(), v.at("max").get<double>()});
    }
    const std::string mode = json.at("mode").get<std::string>();
    if (mode != "joint" && mode != "per_variable") {
      throw std::invalid_argument("tile coder: unknown mode '" + mode + "'");
    }
    return TileCoder(std::move(variables), json.at("tiles").get<int>(),
                     json.at("tilings").get<int>(),
                     mode == "joint" ? TilingMode::joint : TilingMode::per_variable);
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(std::string("tile coder: ") + e.what());
  }
}

}  // namespace icosa::coordination::learners
