#include "coordination/domains/poi_field.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace icosa::coordination::domains {

PoiField::PoiField(std::vector<Poi> pois, double beta) : pois_(std::move(pois)), beta_(beta) {
  if (!(beta > 0.0)) throw std::invalid_argument("PoiField: beta must be positive");
  if (pois_.empty()) {
    cell_start_.assign(2, 0);
    return;
  }
  Vec2 low{std::numeric_limits<double>::max(), std::numeric_limits<double>::max()};
  Vec2 high{std::numeric_limits<double>::lowest(), std::numeric_limits<double>::lowest()};
  for (const Poi& poi : pois_) {
    low = {std::min(low.x, poi.position.x), std::min(low.y, poi.position.y)};
    high = {std::max(high.x, poi.position.x), std::max(high.y, poi.position.y)};
  }
  origin_ = low;
  columns_ = static_cast<long>(std::floor((high.x - low.x) / beta_)) + 1;
  rows_ = static_cast<long>(std::floor((high.y - low.y) / beta_)) + 1;
  const auto cells = static_cast<std::size_t>(columns_ * rows_);
  std::vector<std::size_t> cell_of(pois_.size());
  cell_start_.assign(cells + 1, 0);
  for (std::size_t p = 0; p < pois_.size(); ++p) {
    const long cx = cell_coordinate(pois_[p].position.x, origin_.x);
    const long cy = cell_coordinate(pois_[p].position.y, origin_.y);
    cell_of[p] = static_cast<std::size_t>(cy * columns_ + cx);
    ++cell_start_[cell_of[p] + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) cell_start_[c + 1] += cell_start_[c];
  cell_pois_.resize(pois_.size());
  std::vector<std::size_t> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t p = 0; p < pois_.size(); ++p) cell_pois_[fill[cell_of[p]]++] = p;
}

long PoiField::cell_coordinate(double value, double origin) const {
  // Far-away points land outside the grid (and find no cell); clamp to stay in long range.
  const double cell = std::floor((value - origin) / beta_);
  return static_cast<long>(std::clamp(cell, -2.0, 1e15));
}

double PoiField::global_reward(std::span<const Vec2> agents) const {
  // Per POI, the distance of the closest agent within beta (beta means none).
  std::vector<double> closest(pois_.size(), beta_);
  for (const Vec2& agent : agents) {
    for_each_near(agent, [&](std::size_t p, double d) { closest[p] = std::min(closest[p], d); });
  }
  double total = 0.0;
  for (std::size_t p = 0; p < pois_.size(); ++p) total += pois_[p].value * (beta_ - closest[p]);
  return total;
}

double PoiField::poi_observation(std::size_t poi, std::span<const Vec2> agents) const {
  double closest = beta_;
  for (const Vec2& agent : agents)
    closest = std::min(closest, distance(agent, pois_[poi].position));
  return pois_[poi].value * (beta_ - closest);
}

std::size_t PoiField::pois_observed(std::span<const Vec2> agents) const {
  std::vector<char> seen(pois_.size(), 0);
  for (const Vec2& agent : agents) {
    for_each_near(agent, [&](std::size_t p, double) { seen[p] = 1; });
  }
  return static_cast<std::size_t>(std::count(seen.begin(), seen.end(), 1));
}

std::size_t PoiField::redundant_agents(std::span<const Vec2> agents) const {
  constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  // Per POI: the closest agent within beta (kNone when two tie) and its distance.
  std::vector<std::size_t> closest(pois_.size(), kNone);
  std::vector<double> closest_distance(pois_.size(), beta_);
  std::vector<char> tied(pois_.size(), 0);
  for (std::size_t a = 0; a < agents.size(); ++a) {
    for_each_near(agents[a], [&](std::size_t p, double d) {
      if (d < closest_distance[p]) {
        closest[p] = a;
        closest_distance[p] = d;
        tied[p] = 0;
      } else if (d == closest_distance[p]) {
        tied[p] = 1;
      }
    });
  }
  std::vector<char> adds(agents.size(), 0);
  for (std::size_t p = 0; p < pois_.size(); ++p) {
    if (closest[p] != kNone && !tied[p] && pois_[p].value > 0.0) adds[closest[p]] = 1;
  }
  return agents.size() - static_cast<std::size_t>(std::count(adds.begin(), adds.end(), 1));
}

void PoiField::pois_near(Vec2 point, std::vector<std::size_t>& out) const {
  out.clear();
  for_each_near(point, [&](std::size_t p, double) { out.push_back(p); });
  std::sort(out.begin(), out.end());
}

}  // namespace icosa::coordination::domains
