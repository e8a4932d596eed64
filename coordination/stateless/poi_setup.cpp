#include "coordination/stateless/poi_setup.hpp"

#include <cmath>

#include <random>

#include "coordination/domains/poi_layout.hpp"
#include "coordination/stateless/stateless_params.hpp"

namespace icosa::coordination::stateless {

PoiSetup read_poi_setup(sim::config::ParameterReader& params) {
  const double width = params.get_positive("width", 60.0);
  const double height = params.get_positive("height", 60.0);
  const double beta = params.get_positive("beta", 8.0);
  const std::size_t count = read_count(params, "pois", 12, 1);
  const auto layout_field = params.get_field("layout", "a POI layout name", "uniform");
  const domains::PoiLayout layout = layout_field.defined() ? domains::parse_poi_layout(layout_field)
                                                           : domains::PoiLayout::uniform;
  const auto seed = static_cast<std::uint64_t>(read_count(params, "layout_seed", 1, 0));
  const double value_min = params.get_positive("poi_value_min", 1.0);
  const double value_max = params.get_positive("poi_value_max", 1.0);
  if (value_max < value_min) params.field("poi_value_max").fail("must be >= poi_value_min");
  std::vector<domains::Poi> pois = make_poi_layout(layout, count, width, height, seed);
  std::mt19937_64 rng(seed ^ 0x9e3779b97f4a7c15ULL);
  std::uniform_real_distribution<double> value(value_min, value_max);
  for (domains::Poi& poi : pois) poi.value = value_min == value_max ? value_min : value(rng);
  const double cell = params.get_positive("cell_size", 3.0);
  return PoiSetup{domains::PoiField(std::move(pois), beta), domains::CellGrid(width, height, cell)};
}

double mean_ris_fraction_at_pois(const PoiSetup& setup, const ris::RisTable& ris) {
  double sum = 0.0;
  for (const domains::Poi& poi : setup.field.pois())
    sum += ris.of(setup.grid.cell_of(poi.position)).fraction();
  return sum / static_cast<double>(setup.field.pois().size());
}

double random_cell_fraction(const PoiSetup& setup, double level) {
  const double cells = static_cast<double>(setup.grid.size());
  return std::round(level * cells) / cells;
}

}  // namespace icosa::coordination::stateless
