#pragma once

#include <vector>

#include "components/runtime/component.hpp"
#include "coordination/domains/poi_field.hpp"

namespace icosa::components::coordinator {

// The POIs a `poi_source` publishes, from its parameters (exposed for tests).
//
// Parameters: either layout ("corners" | "one_corner" | "uniform" |
// "concentrated", placed by coordination::domains::make_poi_layout) with count 4,
// width_m 50, height_m 50 and seed 1; or positions_m [x0, y0, x1, y1, ...]
// with values [v0, v1, ...] (default 1 each). Not both.
std::vector<coordination::domains::Poi> read_poi_list(runtime::Parameters& params);

// Publishes a mission's POIs once on `poi_set` (latched: transient local, so
// components that start later still get them). POI ids are the list indices.
//
// Parameters: those of read_poi_list, observation_radius_m 5 (the beta of
// eq. 6.1, carried in the sample).
class PoiSource final : public runtime::Component {
 public:
  using Component::Component;

 private:
  void on_configure(runtime::Parameters& params) override;
  void on_activate() override;

  msg::PoiSet sample_;
  runtime::Publisher<msg::PoiSet> out_;
};

}  // namespace icosa::components::coordinator
