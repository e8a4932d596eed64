#pragma once

// The field, POIs and location grid the two multi-robot RIS experiments read from params:
//   width, height     the field [0,width] x [0,height]
//   beta              observation distance (eq. 6.1)
//   pois, layout      POI count and layout (corners, one_corner, uniform, concentrated)
//   poi_value_min/max POI values drawn uniformly in [min, max] (1 and 1: all equal)
//   layout_seed       the POIs are the same in every run (Figure 6.4 shows fixed layouts)
//   cell_size         the location map: square cells of this size

#include <cstdint>

#include "coordination/domains/cell_grid.hpp"
#include "coordination/domains/poi_field.hpp"
#include "coordination/ris/ris_table.hpp"
#include "sim/config/parameter_reader.hpp"

namespace icosa::coordination::stateless {

struct PoiSetup {
  domains::PoiField field;
  domains::CellGrid grid;
};

PoiSetup read_poi_setup(sim::config::ParameterReader& params);

// Where the D+RIS point sits on the information axis: the RIS fraction of an agent at a
// POI (where converged agents stand), averaged over the POIs.
double mean_ris_fraction_at_pois(const PoiSetup& setup, const ris::RisTable& ris);
// The fraction of cells a random mask of `level` really shows (whole cells).
double random_cell_fraction(const PoiSetup& setup, double level);

}  // namespace icosa::coordination::stateless
