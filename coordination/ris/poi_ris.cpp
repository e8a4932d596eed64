#include "coordination/ris/poi_ris.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "coordination/rewards/poi_rewards.hpp"

namespace icosa::coordination::ris {

std::vector<domains::Vec2> cell_samples(const domains::CellGrid& grid, std::size_t cell,
                                        int samples_per_axis) {
  if (samples_per_axis < 1) throw std::invalid_argument("cell_samples: needs >= 1 per axis");
  const domains::Vec2 low = grid.min_corner(cell);
  const domains::Vec2 high = grid.max_corner(cell);
  std::vector<domains::Vec2> points;
  const int k = samples_per_axis;
  for (int j = 0; j < k; ++j) {
    for (int i = 0; i < k; ++i) {
      // Cell-centred lattice: (i + 0.5) / k of the way across.
      const double fx = (i + 0.5) / k;
      const double fy = (j + 0.5) / k;
      points.push_back({low.x + fx * (high.x - low.x), low.y + fy * (high.y - low.y)});
    }
  }
  return points;
}

EffectFunction poi_effect(const domains::PoiField& field, const domains::CellGrid& grid,
                          PoiRisOptions options) {
  // Per cell, its sample points that observe some POI. A sample that observes nothing has
  // no effect on anyone (as B), and as A its D and L are 0 with or without B (they sum over
  // the POIs within beta of A, eq. 6.12): such pairs need no evaluation.
  auto observing = std::make_shared<std::vector<std::vector<domains::Vec2>>>(grid.size());
  auto all = std::make_shared<std::vector<std::vector<domains::Vec2>>>(grid.size());
  std::vector<std::size_t> near;
  for (std::size_t cell = 0; cell < grid.size(); ++cell) {
    (*all)[cell] = cell_samples(grid, cell, options.samples_per_axis);
    for (const domains::Vec2 point : (*all)[cell]) {
      field.pois_near(point, near);
      if (!near.empty()) (*observing)[cell].push_back(point);
    }
  }
  return [&field, options, observing, all](std::size_t loc1, std::size_t loc2) {
    const auto& as =
        options.reward == rewards::RewardKind::global ? (*all)[loc1] : (*observing)[loc1];
    const auto& bs = (*observing)[loc2];
    double strongest = 0.0;
    for (const domains::Vec2 a : as) {
      const std::array<domains::Vec2, 1> alone{a};
      const double without = poi_reward(field, options.reward, alone, 0);
      for (const domains::Vec2 b : bs) {
        const std::array<domains::Vec2, 2> both{a, b};
        const double effect = poi_reward(field, options.reward, both, 0) - without;
        if (std::abs(effect) > std::abs(strongest)) strongest = effect;
      }
    }
    return strongest;
  };
}

RisTable make_poi_ris(const domains::PoiField& field, const domains::CellGrid& grid,
                      PoiRisOptions options) {
  return RisTable(grid.size(), poi_effect(field, grid, options));
}

rewards::InformationMask poi_difference_ris_reference(const domains::PoiField& field,
                                                      const domains::CellGrid& grid,
                                                      std::size_t loc1) {
  rewards::InformationMask ris(grid.size());
  std::vector<std::size_t> near;
  field.pois_near(grid.centre(loc1), near);
  for (std::size_t loc2 = 0; loc2 < grid.size(); ++loc2) {
    const domains::Vec2 c = grid.centre(loc2);
    for (const std::size_t p : near) {
      if (distance(c, field.pois()[p].position) < field.beta()) {
        ris.set(loc2);
        break;
      }
    }
  }
  return ris;
}

}  // namespace icosa::coordination::ris
