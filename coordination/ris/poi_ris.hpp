#pragma once

// RIS adapter of the POI multi-robot problems: the locations are the cells of a CellGrid over
// the field. Agent A stands in cell loc1, agent B in cell loc2, and the effect is
// R_A({A, B}) - R_A({A}) (eq. 6.8) for the chosen reward (D by default).
//
// samples_per_axis = 1 places both agents at the cell centres (exact for the abstract problem,
// whose actions are the cell centres). With k > 1 each agent is tried at k x k points spread
// over its cell and loc2 joins RIS(loc1) when any pair interacts: for robots anywhere inside
// their cells (the stochastic problem).
//
// For D the result is known in closed form (eq. 6.12): B matters to A exactly when some POI
// lies strictly within beta of both, so RIS(loc1) is the set of cells whose centre is inside
// the union of the beta-discs around the POIs within beta of loc1's centre
// (poi_difference_ris_reference, used by the tests).

#include "coordination/domains/cell_grid.hpp"
#include "coordination/domains/poi_field.hpp"
#include "coordination/rewards/reward_kind.hpp"
#include "coordination/ris/ris_table.hpp"

namespace icosa::coordination::ris {

struct PoiRisOptions {
  rewards::RewardKind reward = rewards::RewardKind::difference;
  int samples_per_axis = 1;
};

// The k x k sample points of a cell (k = 1: the centre).
std::vector<domains::Vec2> cell_samples(const domains::CellGrid& grid, std::size_t cell,
                                        int samples_per_axis);

// `field` and `grid` must outlive the function.
EffectFunction poi_effect(const domains::PoiField& field, const domains::CellGrid& grid,
                          PoiRisOptions options = {});
RisTable make_poi_ris(const domains::PoiField& field, const domains::CellGrid& grid,
                      PoiRisOptions options = {});

// The closed form for D with agents at cell centres (see above).
rewards::InformationMask poi_difference_ris_reference(const domains::PoiField& field,
                                                      const domains::CellGrid& grid,
                                                      std::size_t loc1);

}  // namespace icosa::coordination::ris
