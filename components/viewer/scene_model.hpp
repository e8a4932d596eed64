#pragma once

#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "icosa/msg/all_types.h"

namespace icosa::components::viewer {

// What the viewer shows, built from the domain's samples (live or from a bag) with no DDS and
// no server: robots (rods, cables coloured by tension, contacts), terrain and obstacles, POIs
// and who observes each, planned paths and driven tracks, the score. It hands out
// foxglove.SceneUpdate messages (JSON) of what changed, and metrics for the plots.
// Not thread safe: the caller serialises (the viewer service holds one lock).
class SceneModel {
 public:
  void on_world_map(const msg::WorldMap& map);
  void on_ground_truth(const msg::GroundTruth& state);
  void on_muscle_state(const msg::MuscleState& muscles);
  void on_poi_set(const msg::PoiSet& pois);
  void on_task_assignment(const msg::TaskAssignment& assignment);
  void on_path(const msg::Path& path);
  void on_mission_score(const msg::MissionScore& score);
  void on_clock(const msg::Clock& clock);
  // Forgets everything but the world maps (a bag seek rebuilds the rest).
  void clear_dynamic();

  // A SceneUpdate of the entities changed since the last call, or nullopt when none did.
  std::optional<nlohmann::json> take_scene_update();
  // A SceneUpdate of every entity (for a client that just subscribed).
  nlohmann::json full_scene() const;
  // {"sim_time_s", "robots": [{id, speed_m_s, energy_j, x_m, y_m}], "score": {...} | null}.
  nlohmann::json metrics() const;

 private:
  struct Robot {
    std::optional<msg::GroundTruth> state;
    std::optional<msg::MuscleState> muscles;
    std::vector<msg::Vector3> track;
    double energy_j = 0.0;  // motor work reeling cable in against its tension
    std::int32_t assigned_poi = -1;
  };
  nlohmann::json robot_entity(std::uint32_t id, const Robot& robot) const;
  nlohmann::json track_entity(std::uint32_t id, const Robot& robot) const;
  nlohmann::json pois_entity() const;
  nlohmann::json path_entity(std::uint32_t id) const;
  std::vector<nlohmann::json> map_entities() const;
  const msg::RobotStructure* structure_of(std::uint32_t id) const;
  void touch(const std::string& entity) { dirty_.insert(entity); }

  std::vector<msg::WorldMap> maps_;  // one per world (a mission may split robots over worlds)
  std::map<std::uint32_t, Robot> robots_;
  std::optional<msg::PoiSet> pois_;
  std::map<std::uint32_t, msg::Path> paths_;
  std::optional<msg::MissionScore> score_;
  double sim_time_s_ = 0.0;
  std::set<std::string> dirty_;
};

}  // namespace icosa::components::viewer
