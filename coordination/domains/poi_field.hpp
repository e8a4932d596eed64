#pragma once

// The points of interest (POIs) of one episode and the observation distance beta of
// eq. 6.1: G(z) = sum_p value_p * max(0, beta - min_a distance(a, p)). A POI is observed
// by an agent strictly closer than beta. A uniform grid of cell size beta indexes the POIs,
// so the POIs near a point are found in the 3x3 cells around it and G costs
// O(agents * POIs near each agent), not O(agents * POIs).

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <span>
#include <vector>

#include "coordination/domains/vec2.hpp"

namespace icosa::coordination::domains {

struct Poi {
  Vec2 position;
  double value = 1.0;
};

class PoiField {
 public:
  PoiField(std::vector<Poi> pois, double beta);

  const std::vector<Poi>& pois() const { return pois_; }
  double beta() const { return beta_; }

  // eq. 6.1: sum_p value_p * max(0, beta - min_a distance(a, p)).
  double global_reward(std::span<const Vec2> agents) const;
  // One POI's term of eq. 6.1 (the task-specific G_i of HELM).
  double poi_observation(std::size_t poi, std::span<const Vec2> agents) const;
  // How many POIs have some agent strictly within beta.
  std::size_t pois_observed(std::span<const Vec2> agents) const;
  // How many agents add nothing to G: removing one leaves G unchanged (its difference reward
  // D_i is 0) because it is not the one closest agent of any POI within beta. Two agents at
  // exactly the same distance of a POI share it and neither adds anything there.
  std::size_t redundant_agents(std::span<const Vec2> agents) const;
  // Indices of the POIs strictly within beta of a point, ascending; `out` is cleared first.
  void pois_near(Vec2 point, std::vector<std::size_t>& out) const;

  // Calls fn(poi index, distance) for every POI strictly within beta of `point`.
  template <class Fn>
  void for_each_near(Vec2 point, Fn&& fn) const;

 private:
  long cell_coordinate(double value, double origin) const;

  std::vector<Poi> pois_;
  double beta_;
  Vec2 origin_;
  long columns_ = 1, rows_ = 1;
  std::vector<std::size_t> cell_start_;  // CSR over cells: POIs of cell c are
  std::vector<std::size_t> cell_pois_;   // cell_pois_[cell_start_[c] .. cell_start_[c+1])
};

template <class Fn>
void PoiField::for_each_near(Vec2 point, Fn&& fn) const {
  if (pois_.empty()) return;
  const long cx = cell_coordinate(point.x, origin_.x);
  const long cy = cell_coordinate(point.y, origin_.y);
  const double beta2 = beta_ * beta_;
  for (long y = std::max(0L, cy - 1); y <= std::min(rows_ - 1, cy + 1); ++y) {
    for (long x = std::max(0L, cx - 1); x <= std::min(columns_ - 1, cx + 1); ++x) {
      const auto cell = static_cast<std::size_t>(y * columns_ + x);
      for (std::size_t k = cell_start_[cell]; k < cell_start_[cell + 1]; ++k) {
        const std::size_t p = cell_pois_[k];
        const double d2 = distance_squared(point, pois_[p].position);
        if (d2 < beta2) fn(p, std::sqrt(d2));
      }
    }
  }
}

}  // namespace icosa::coordination::domains
