#include "coordination/rewards/poi_rewards.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace icosa::coordination::rewards {
namespace {

// Distance from POI p to the closest agent other than `agent`, capped at beta.
double closest_other(const domains::PoiField& field, std::span<const domains::Vec2> agents,
                     std::size_t agent, std::size_t poi) {
  const domains::Vec2 where = field.pois()[poi].position;
  double best2 = field.beta() * field.beta();
  for (std::size_t j = 0; j < agents.size(); ++j) {
    if (j != agent) best2 = std::min(best2, distance_squared(agents[j], where));
  }
  return std::sqrt(best2);
}

}  // namespace

double local_reward(const domains::PoiField& field, std::span<const domains::Vec2> agents,
                    std::size_t agent) {
  double total = 0.0;
  field.for_each_near(agents[agent], [&](std::size_t p, double d) {
    total += field.pois()[p].value * (field.beta() - d);
  });
  return total;
}

double difference_reward(const domains::PoiField& field, std::span<const domains::Vec2> agents,
                         std::size_t agent) {
  double total = 0.0;
  field.for_each_near(agents[agent], [&](std::size_t p, double d) {
    total += field.pois()[p].value * std::max(0.0, closest_other(field, agents, agent, p) - d);
  });
  return total;
}

double poi_difference_reward(const domains::PoiField& field, std::span<const domains::Vec2> agents,
                             std::size_t agent, std::size_t poi) {
  const double own = std::min(field.beta(), distance(agents[agent], field.pois()[poi].position));
  return field.pois()[poi].value * std::max(0.0, closest_other(field, agents, agent, poi) - own);
}

double poi_local_reward(const domains::PoiField& field, std::span<const domains::Vec2> agents,
                        std::size_t agent, std::size_t poi) {
  const double d = distance(agents[agent], field.pois()[poi].position);
  return field.pois()[poi].value * std::max(0.0, field.beta() - d);
}

double poi_reward(const domains::PoiField& field, RewardKind kind,
                  std::span<const domains::Vec2> agents, std::size_t agent) {
  switch (kind) {
    case RewardKind::global:
      return field.global_reward(agents);
    case RewardKind::local:
      return local_reward(field, agents, agent);
    case RewardKind::difference:
      return difference_reward(field, agents, agent);
  }
  return 0.0;
}

double difference_reward_seen(const domains::PoiField& field, std::span<const domains::Vec2> agents,
                              std::size_t agent, const std::function<bool(std::size_t)>& seen) {
  std::vector<domains::Vec2> known;
  known.reserve(agents.size());
  known.push_back(agents[agent]);
  for (std::size_t j = 0; j < agents.size(); ++j) {
    if (j != agent && seen(j)) known.push_back(agents[j]);
  }
  return difference_reward(field, known, 0);
}

double difference_reward_partial(const domains::PoiField& field,
                                 std::span<const domains::Vec2> agents, std::size_t agent,
                                 const domains::CellGrid& locations,
                                 const InformationMask& visible) {
  // Section 6.1.2: "the information attached to a location is existence of another agent".
  // A hidden location hides the agents there; the POIs are the mission's, known to all.
  std::vector<domains::Vec2> known;
  known.reserve(agents.size());
  known.push_back(agents[agent]);
  for (std::size_t j = 0; j < agents.size(); ++j) {
    if (j != agent && visible.visible(locations.cell_of(agents[j]))) known.push_back(agents[j]);
  }
  std::vector<std::size_t> near;
  field.pois_near(agents[agent], near);
  double d = 0.0;
  for (const std::size_t p : near) d += poi_difference_reward(field, known, 0, p);
  return d;
}

}  // namespace icosa::coordination::rewards
