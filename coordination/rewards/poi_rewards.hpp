#pragma once

// Rewards of agent i in the POI domains (eq. 6.1); `agents` holds every agent's position.
//   L_i  what agent i would observe alone: sum_p v_p max(0, beta - d(i, p))
//   D_i  G(z) - G(z - z_i) (agent removed, c_i = no agent), computed incrementally over the
//        POIs within beta of agent i only (eq. 6.12):
//        D_i = sum_{p near i} v_p max(0, min(beta, d_others(p)) - d(i, p))
// Task-specific versions take one POI as the task (section 6.2.1, the G_i of HELM).

#include <cstddef>
#include <functional>
#include <span>

#include "coordination/domains/cell_grid.hpp"
#include "coordination/domains/poi_field.hpp"
#include "coordination/rewards/information_mask.hpp"
#include "coordination/rewards/reward_kind.hpp"

namespace icosa::coordination::rewards {

double local_reward(const domains::PoiField& field, std::span<const domains::Vec2> agents,
                    std::size_t agent);
double difference_reward(const domains::PoiField& field, std::span<const domains::Vec2> agents,
                         std::size_t agent);
double poi_difference_reward(const domains::PoiField& field, std::span<const domains::Vec2> agents,
                             std::size_t agent, std::size_t poi);
double poi_local_reward(const domains::PoiField& field, std::span<const domains::Vec2> agents,
                        std::size_t agent, std::size_t poi);
// Agent `agent`'s reward of the given kind (G is the same for everyone).
double poi_reward(const domains::PoiField& field, RewardKind kind,
                  std::span<const domains::Vec2> agents, std::size_t agent);

// D_i from partial information: agent i knows itself and the other agents j with
// seen(j) true; D_i is computed on that partial state.
double difference_reward_seen(const domains::PoiField& field, std::span<const domains::Vec2> agents,
                              std::size_t agent, const std::function<bool(std::size_t)>& seen);
// The same where the information is a mask over the cells of `locations` (section 6.1.2:
// the information of a location is the presence of other agents there): agents in a hidden
// cell are not seen; the POIs are known wherever they are. The RIS of D holds every cell
// whose agents can change D_i, so a mask equal to it gives exactly the full-information D.
double difference_reward_partial(const domains::PoiField& field,
                                 std::span<const domains::Vec2> agents, std::size_t agent,
                                 const domains::CellGrid& locations,
                                 const InformationMask& visible);

}  // namespace icosa::coordination::rewards
