#pragma once

// The top-down picture of a mission: obstacles, POIs with their observation circles, the
// paths the router planned and the tracks the robots drove. Written as a gnuplot data file
// and script (editable) and rendered to PNG when gnuplot is installed.

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "coordination/domains/poi_field.hpp"
#include "coordination/routing/obstacle_map.hpp"

namespace icosa::components::mission {

struct MissionDrawing {
  coordination::routing::FieldBounds bounds;
  std::vector<sim::world::Obstacle> obstacles;
  std::vector<coordination::domains::Poi> pois;
  double observation_radius_m = 0.0;
  std::map<std::uint32_t, std::vector<std::vector<coordination::domains::Vec2>>>
      paths;  // every plan
  std::map<std::uint32_t, std::vector<coordination::domains::Vec2>> tracks;
};

// Writes <stem>.dat and <stem>.gp beside `png` and runs gnuplot. Empty on success, else why
// no PNG was made (the data and script are written either way).
std::string draw_mission(const std::filesystem::path& png, const MissionDrawing& drawing,
                         const std::string& title);

}  // namespace icosa::components::mission
