#include "components/coordinator/poi_source.hpp"

#include <string>

#include "components/runtime/message_time.hpp"
#include "coordination/domains/poi_layout.hpp"

namespace icosa::components::coordinator {

std::vector<coordination::domains::Poi> read_poi_list(runtime::Parameters& params) {
  const bool explicit_list = params.has("positions_m");
  if (explicit_list) {
    for (const char* key : {"layout", "count", "width_m", "height_m", "seed"}) {
      if (params.has(key)) {
        params.fields().child(key).fail("is not read with positions_m (give one or the other)");
      }
    }
    const auto positions = params.get<std::vector<double>>("positions_m", {});
    const auto values = params.get<std::vector<double>>("values", {});
    const auto field = params.fields().child("positions_m");
    if (positions.empty() || positions.size() % 2 != 0) {
      field.fail("needs x, y pairs: [x0, y0, x1, y1, ...]");
    }
    const std::size_t count = positions.size() / 2;
    if (!values.empty() && values.size() != count) {
      params.fields().child("values").fail("needs one value per POI (" + std::to_string(count) +
                                           ")");
    }
    std::vector<coordination::domains::Poi> pois;
    for (std::size_t i = 0; i < count; ++i) {
      pois.push_back(coordination::domains::Poi{
          coordination::domains::Vec2{positions[2 * i], positions[2 * i + 1]},
          values.empty() ? 1.0 : values[i]});
    }
    return pois;
  }
  if (params.has("values")) {
    params.fields().child("values").fail("is only read with positions_m");
  }
  params.get<std::string>("layout", "corners");  // marks it read; parsed below for its location
  const sim::config::YamlField layout_field = params.fields().child("layout");
  const coordination::domains::PoiLayout layout =
      layout_field.defined() ? coordination::domains::parse_poi_layout(layout_field)
                             : coordination::domains::PoiLayout::corners;
  const int count = params.get<int>("count", 4);
  if (count < 1 || count > 4096) params.fields().child("count").fail("must lie in [1, 4096]");
  const double width = params.get_in_range("width_m", 50.0, 1e-3, 1e6);
  const double height = params.get_in_range("height_m", 50.0, 1e-3, 1e6);
  const auto seed = params.get<std::int64_t>("seed", 1);
  return coordination::domains::make_poi_layout(layout, static_cast<std::size_t>(count), width,
                                                height, static_cast<std::uint64_t>(seed));
}

void PoiSource::on_configure(runtime::Parameters& params) {
  const std::vector<coordination::domains::Poi> pois = read_poi_list(params);
  sample_.observation_radius_m(params.get_in_range("observation_radius_m", 5.0, 1e-6, 1e6));
  for (std::size_t i = 0; i < pois.size(); ++i) {
    msg::Poi poi;
    poi.poi_id(static_cast<std::uint32_t>(i));
    poi.position_m().x(pois[i].position.x);
    poi.position_m().y(pois[i].position.y);
    poi.position_m().z(0.0);
    poi.value(pois[i].value);
    sample_.pois().push_back(poi);
  }
  out_ = create_publisher(runtime::topics::poi_set);
}

void PoiSource::on_activate() {
  sample_.stamp(runtime::to_message_time(now()));
  out_.publish(sample_);
}

}  // namespace icosa::components::coordinator
