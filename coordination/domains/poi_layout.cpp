#include "coordination/domains/poi_layout.hpp"

#include <algorithm>
#include <array>
#include <random>
#include <stdexcept>

#include "sim/config/enum_names.hpp"

namespace icosa::coordination::domains {
namespace {

constexpr sim::config::EnumNames<PoiLayout, 4> kLayoutNames{
    "POI layout",
    {{PoiLayout::corners, "corners"},
     {PoiLayout::one_corner, "one_corner"},
     {PoiLayout::uniform, "uniform"},
     {PoiLayout::concentrated, "concentrated"}},
    {": use ", ", ", " or ", ""}};

}  // namespace

PoiLayout poi_layout_from_string(const std::string& name) { return kLayoutNames.parse(name); }

PoiLayout parse_poi_layout(const sim::config::YamlField& field) {
  const auto name = field.as<std::string>();
  try {
    return poi_layout_from_string(name);
  } catch (const std::invalid_argument& error) {
    field.fail(error.what());
  }
}

std::string to_string(PoiLayout layout) {
  return std::string(kLayoutNames.name_of(layout, "unknown"));
}

std::vector<Poi> make_poi_layout(PoiLayout layout, std::size_t count, double width, double height,
                                 std::uint64_t seed) {
  if (!(width > 0.0) || !(height > 0.0)) {
    throw std::invalid_argument("make_poi_layout: the field must have a positive size");
  }
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double m = 0.1 * std::min(width, height);
  auto clamp_in = [&](Vec2 p) {
    return Vec2{std::clamp(p.x, 0.0, width), std::clamp(p.y, 0.0, height)};
  };
  std::vector<Poi> pois;
  pois.reserve(count);
  const std::array<Vec2, 4> corners{Vec2{m, m}, Vec2{width - m, m}, Vec2{width - m, height - m},
                                    Vec2{m, height - m}};
  std::normal_distribution<double> gauss(0.0, m);
  for (std::size_t k = 0; k < count; ++k) {
    Vec2 p;
    switch (layout) {
      case PoiLayout::corners:
        p = corners[k % 4] + Vec2{(unit(rng) - 0.5) * m, (unit(rng) - 0.5) * m};
        break;
      case PoiLayout::one_corner:
        p = Vec2{width - 0.5 * m - 2.0 * m * unit(rng), height - 0.5 * m - 2.0 * m * unit(rng)};
        break;
      case PoiLayout::uniform:
        p = Vec2{width * unit(rng), height * unit(rng)};
        break;
      case PoiLayout::concentrated:
        p = Vec2{0.7 * width + gauss(rng), 0.7 * height + gauss(rng)};
        break;
    }
    pois.push_back(Poi{clamp_in(p), 1.0});
  }
  return pois;
}

}  // namespace icosa::coordination::domains
