#pragma once

// How the POIs of an episode are placed in the field [0,width] x [0,height] (section 6.2.3
// and Figure 6.4). With m = 0.1 * min(width, height):
//   corners      POI k goes to corner k mod 4 (round robin: (m,m), (W-m,m), (W-m,H-m),
//                (m,H-m)), jittered uniformly within m/2 of that inset corner.
//   one_corner   all POIs uniform in the square of side 2m whose outer corner is (W-m/2, H-m/2):
//                every POI near the top-right corner.
//   uniform      uniform over the whole field.
//   concentrated a Gaussian cluster centred at (0.7 W, 0.7 H), standard deviation m,
//                clamped into the field.
// Every POI has value 1. The result is deterministic in the seed and lies inside the field.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "coordination/domains/poi_field.hpp"
#include "sim/config/yaml_field.hpp"

namespace icosa::coordination::domains {

enum class PoiLayout { corners, one_corner, uniform, concentrated };

// "corners", "one_corner", "uniform", "concentrated"; anything else fails naming the field.
PoiLayout parse_poi_layout(const sim::config::YamlField& field);
// The same from a plain string; an unknown name throws std::invalid_argument.
PoiLayout poi_layout_from_string(const std::string& name);
std::string to_string(PoiLayout layout);

std::vector<Poi> make_poi_layout(PoiLayout layout, std::size_t count, double width, double height,
                                 std::uint64_t seed);

}  // namespace icosa::coordination::domains
