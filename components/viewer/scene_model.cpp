#include "components/viewer/scene_model.hpp"

#include <algorithm>
#include <cmath>

#include "components/viewer/foxglove/foxglove_scene.hpp"

namespace icosa::components::viewer {
namespace {

namespace fg = foxglove;

constexpr double kTrackStepM = 0.1;  // a track point per this much travel
constexpr std::size_t kMaxTrackPoints = 4000;
constexpr int kMaxTerrainCells = 60;       // per side: terrain JSON stays a few hundred KB
constexpr double kMinRodDiameterM = 0.06;  // thin rods still show from afar
constexpr fg::Rgba kTerrainColor{0.32, 0.36, 0.34, 1.0};
constexpr fg::Rgba kObstacleColor{0.45, 0.50, 0.62, 1.0};
constexpr fg::Rgba kPoiIdle{0.70, 0.70, 0.75, 0.9};
constexpr fg::Rgba kPoiObserved{0.20, 0.90, 0.40, 0.9};
constexpr fg::Rgba kContactColor{1.0, 1.0, 1.0, 1.0};

double seconds(const msg::Time& t) { return t.sec() + t.nanosec() * 1e-9; }
fg::Point point_of(const msg::Vector3& v) { return {v.x(), v.y(), v.z()}; }
double distance_xy(const msg::Vector3& a, const msg::Vector3& b) {
  return std::hypot(a.x() - b.x(), a.y() - b.y());
}

}  // namespace

void SceneModel::on_world_map(const msg::WorldMap& map) {
  // A world republishing its map replaces its own earlier one.
  const auto same_world = [&](const msg::WorldMap& other) {
    return other.world().to_string() == map.world().to_string();
  };
  maps_.erase(std::remove_if(maps_.begin(), maps_.end(), same_world), maps_.end());
  maps_.push_back(map);
  touch("terrain");
  for (const auto& robot : map.robots()) touch("robot/" + std::to_string(robot.robot_id()));
}

void SceneModel::on_ground_truth(const msg::GroundTruth& state) {
  Robot& robot = robots_[state.robot_id()];
  const msg::Vector3& position = state.body_pose().position_m();
  if (robot.track.empty() || distance_xy(robot.track.back(), position) >= kTrackStepM) {
    if (robot.track.size() >= kMaxTrackPoints) robot.track.erase(robot.track.begin());
    robot.track.push_back(position);
    touch("track/" + std::to_string(state.robot_id()));
  }
  robot.state = state;
  sim_time_s_ = std::max(sim_time_s_, seconds(state.stamp()));
  touch("robot/" + std::to_string(state.robot_id()));
  if (pois_) touch("pois");
}

void SceneModel::on_muscle_state(const msg::MuscleState& muscles) {
  Robot& robot = robots_[muscles.robot_id()];
  if (robot.muscles) {
    for (std::size_t c = 0; c < muscles.tensions_n().size(); ++c) {
      const double reeled = robot.muscles->rest_lengths_m()[c] - muscles.rest_lengths_m()[c];
      if (reeled > 0) robot.energy_j += reeled * muscles.tensions_n()[c];
    }
  }
  robot.muscles = muscles;
  touch("robot/" + std::to_string(muscles.robot_id()));
}

void SceneModel::on_poi_set(const msg::PoiSet& pois) {
  pois_ = pois;
  touch("pois");
}

void SceneModel::on_task_assignment(const msg::TaskAssignment& assignment) {
  robots_[assignment.robot_id()].assigned_poi = assignment.poi_id();
  if (pois_) touch("pois");
}

void SceneModel::on_path(const msg::Path& path) {
  paths_[path.robot_id()] = path;
  touch("path/" + std::to_string(path.robot_id()));
}

void SceneModel::on_mission_score(const msg::MissionScore& score) { score_ = score; }

void SceneModel::on_clock(const msg::Clock& clock) {
  sim_time_s_ = std::max(sim_time_s_, seconds(clock.sim_time()));
}

void SceneModel::clear_dynamic() {
  robots_.clear();
  paths_.clear();
  pois_.reset();
  score_.reset();
  sim_time_s_ = 0.0;
  dirty_.clear();
  dirty_.insert("*");  // everything: the client deletes all and gets the full scene
}

const msg::RobotStructure* SceneModel::structure_of(std::uint32_t id) const {
  for (const auto& map : maps_) {
    for (const auto& robot : map.robots()) {
      if (robot.robot_id() == id) return &robot;
    }
  }
  return nullptr;
}

nlohmann::json SceneModel::robot_entity(std::uint32_t id, const Robot& robot) const {
  const msg::GroundTruth& state = *robot.state;
  nlohmann::json entity = fg::entity("robot/" + std::to_string(id), seconds(state.stamp()));
  const msg::RobotStructure* structure = structure_of(id);
  const auto& ends = state.rod_end_positions_m();
  const double diameter =
      std::max(kMinRodDiameterM, structure ? 2.0 * structure->rod_radius_m() : 0.0);
  for (std::size_t r = 0; r < 6; ++r) {
    const std::size_t a = structure ? structure->rod_ends()[2 * r] : 2 * r;
    const std::size_t b = structure ? structure->rod_ends()[2 * r + 1] : 2 * r + 1;
    if (a >= ends.size() || b >= ends.size()) continue;
    entity["cylinders"].push_back(
        fg::cylinder_between(point_of(ends[a]), point_of(ends[b]), diameter, fg::kRodColor));
  }
  if (structure != nullptr) {
    nlohmann::json points = nlohmann::json::array();
    nlohmann::json colors = nlohmann::json::array();
    const double limit = std::max(1.0, structure->tension_limit_n());
    for (std::size_t c = 0; c < 24; ++c) {
      const std::size_t a = structure->cable_ends()[2 * c];
      const std::size_t b = structure->cable_ends()[2 * c + 1];
      if (a >= ends.size() || b >= ends.size()) continue;
      const double tension = robot.muscles ? robot.muscles->tensions_n()[c] : 0.0;
      const nlohmann::json shade = fg::color(fg::tension_color(tension / limit));
      points.push_back(fg::point(point_of(ends[a])));
      points.push_back(fg::point(point_of(ends[b])));
      colors.push_back(shade);
      colors.push_back(shade);
    }
    nlohmann::json cables =
        fg::line(fg::LineType::list, std::move(points), 2.0, fg::tension_color(0));
    cables["colors"] = std::move(colors);
    entity["lines"].push_back(std::move(cables));
  }
  for (std::size_t n = 0; n < ends.size(); ++n) {
    if (state.rod_end_in_contact()[n]) {
      entity["spheres"].push_back(fg::sphere(point_of(ends[n]), 0.12, kContactColor));
    }
  }
  entity["metadata"].push_back({{"key", "robot_id"}, {"value", std::to_string(id)}});
  entity["metadata"].push_back(
      {{"key", "base_face"}, {"value", std::to_string(state.base_face())}});
  return entity;
}

nlohmann::json SceneModel::track_entity(std::uint32_t id, const Robot& robot) const {
  nlohmann::json points = nlohmann::json::array();
  for (const auto& p : robot.track) points.push_back(fg::point({p.x(), p.y(), 0.05}));
  fg::Rgba shade = fg::robot_color(id);
  shade.a = 0.6;
  nlohmann::json entity = fg::entity("track/" + std::to_string(id), sim_time_s_);
  entity["lines"].push_back(fg::line(fg::LineType::strip, std::move(points), 2.0, shade));
  return entity;
}

nlohmann::json SceneModel::path_entity(std::uint32_t id) const {
  const msg::Path& path = paths_.at(id);
  nlohmann::json points = nlohmann::json::array();
  for (const auto& p : path.waypoints_m()) points.push_back(fg::point({p.x(), p.y(), 0.15}));
  nlohmann::json entity = fg::entity("path/" + std::to_string(id), seconds(path.stamp()));
  entity["lines"].push_back(
      fg::line(fg::LineType::strip, std::move(points), 3.0, fg::robot_color(id)));
  return entity;
}

// POIs as one entity: a marker each, green while some robot is within the observation radius,
// its observers and the robots assigned to it in its label.
nlohmann::json SceneModel::pois_entity() const {
  nlohmann::json entity = fg::entity("pois", seconds(pois_->stamp()));
  const double radius = pois_->observation_radius_m();
  for (const auto& poi : pois_->pois()) {
    std::string observers, assigned;
    for (const auto& [id, robot] : robots_) {
      if (robot.state &&
          distance_xy(robot.state->body_pose().position_m(), poi.position_m()) <= radius) {
        observers += (observers.empty() ? "" : ",") + std::to_string(id);
      }
      if (robot.assigned_poi == static_cast<std::int32_t>(poi.poi_id())) {
        assigned += (assigned.empty() ? "" : ",") + std::to_string(id);
      }
    }
    const fg::Rgba shade = observers.empty() ? kPoiIdle : kPoiObserved;
    const fg::Point at = point_of(poi.position_m());
    entity["spheres"].push_back(fg::sphere({at.x, at.y, at.z + 0.4}, 0.6, shade));
    fg::Rgba ring = shade;
    ring.a = 0.18;
    entity["cylinders"].push_back(fg::upright_cylinder({at.x, at.y, at.z}, 2 * radius, 0.03, ring));
    std::string label = "POI " + std::to_string(poi.poi_id());
    if (!observers.empty()) label += " seen by " + observers;
    if (!assigned.empty()) label += " (assigned " + assigned + ")";
    entity["texts"].push_back(fg::text({at.x, at.y, at.z + 1.2}, label, 14, shade));
    entity["metadata"].push_back(
        {{"key", "poi/" + std::to_string(poi.poi_id()) + "/observed_by"}, {"value", observers}});
  }
  return entity;
}

std::vector<nlohmann::json> SceneModel::map_entities() const {
  std::vector<nlohmann::json> entities;
  nlohmann::json terrain = fg::entity("terrain", 0.0);
  nlohmann::json obstacles = fg::entity("obstacles", 0.0);
  for (const auto& map : maps_) {
    if (map.columns() < 2 || map.rows() < 2 ||
        map.heights_m().size() < static_cast<std::size_t>(map.columns()) * map.rows()) {
      continue;
    }
    const int stride =
        std::max(1, (std::max<int>(map.columns(), map.rows()) - 1 + kMaxTerrainCells - 1) /
                        kMaxTerrainCells);
    const int nx = (map.columns() - 1) / stride + 1, ny = (map.rows() - 1) / stride + 1;
    nlohmann::json points = nlohmann::json::array();
    nlohmann::json indices = nlohmann::json::array();
    for (int j = 0; j < ny; ++j) {
      for (int i = 0; i < nx; ++i) {
        const std::size_t index = static_cast<std::size_t>(j * stride) * map.columns() + i * stride;
        points.push_back(
            fg::point({map.origin_x_m() + i * stride * map.spacing_m(),
                       map.origin_y_m() + j * stride * map.spacing_m(), map.heights_m()[index]}));
      }
    }
    for (int j = 0; j + 1 < ny; ++j) {
      for (int i = 0; i + 1 < nx; ++i) {
        const int a = j * nx + i, b = a + 1, c = a + nx, d = c + 1;
        for (const int v : {a, b, d, a, d, c}) indices.push_back(v);
      }
    }
    terrain["triangles"].push_back({{"pose", fg::pose({0, 0, 0})},
                                    {"points", std::move(points)},
                                    {"color", fg::color(kTerrainColor)},
                                    {"colors", nlohmann::json::array()},
                                    {"indices", std::move(indices)}});
    for (const auto& o : map.obstacles()) {
      const double height = o.top_z_m() - o.ground_z_m();
      if (o.shape() == 0) {
        obstacles["cubes"].push_back(fg::cube({o.x_m(), o.y_m(), o.ground_z_m() + height / 2},
                                              {o.size_x_m(), o.size_y_m(), height}, kObstacleColor,
                                              o.yaw_rad()));
      } else {
        obstacles["cylinders"].push_back(fg::upright_cylinder(
            {o.x_m(), o.y_m(), o.ground_z_m()}, 2 * o.radius_m(), height, kObstacleColor));
      }
    }
  }
  entities.push_back(std::move(terrain));
  entities.push_back(std::move(obstacles));
  return entities;
}

std::optional<nlohmann::json> SceneModel::take_scene_update() {
  if (dirty_.empty()) return std::nullopt;
  if (dirty_.count("*")) {
    dirty_.clear();
    nlohmann::json update = full_scene();
    update["deletions"].push_back(
        {{"timestamp", fg::time_of(sim_time_s_)}, {"type", 1}, {"id", ""}});
    return update;
  }
  nlohmann::json entities = nlohmann::json::array();
  for (const std::string& id : dirty_) {
    if (id == "terrain") continue;
    const auto slash = id.find('/');
    const std::string kind = id.substr(0, slash);
    if (kind == "pois") continue;
    const auto robot_id = static_cast<std::uint32_t>(std::stoul(id.substr(slash + 1)));
    if (kind == "robot") {
      const auto found = robots_.find(robot_id);
      if (found != robots_.end() && found->second.state)
        entities.push_back(robot_entity(robot_id, found->second));
    } else if (kind == "track") {
      entities.push_back(track_entity(robot_id, robots_.at(robot_id)));
    } else if (kind == "path") {
      entities.push_back(path_entity(robot_id));
    }
  }
  if (dirty_.count("terrain")) {  // the terrain and obstacles entities, from the maps
    for (auto& entity : map_entities()) entities.push_back(std::move(entity));
  }
  if (dirty_.count("pois") && pois_) {
    entities.push_back(pois_entity());
  }
  dirty_.clear();
  if (entities.empty()) return std::nullopt;
  return fg::scene_update(std::move(entities));
}

nlohmann::json SceneModel::full_scene() const {
  nlohmann::json entities = nlohmann::json::array();
  for (auto& entity : map_entities()) entities.push_back(std::move(entity));
  for (const auto& [id, robot] : robots_) {
    if (robot.state) entities.push_back(robot_entity(id, robot));
    if (!robot.track.empty()) entities.push_back(track_entity(id, robot));
  }
  for (const auto& [id, path] : paths_) entities.push_back(path_entity(id));
  if (pois_) entities.push_back(pois_entity());
  return fg::scene_update(std::move(entities));
}

nlohmann::json SceneModel::metrics() const {
  nlohmann::json robots = nlohmann::json::array();
  for (const auto& [id, robot] : robots_) {
    if (!robot.state) continue;
    const auto& v = robot.state->body_velocity().linear_m_s();
    robots.push_back({{"id", id},
                      {"speed_m_s", std::hypot(v.x(), v.y())},
                      {"energy_j", robot.energy_j},
                      {"x_m", robot.state->body_pose().position_m().x()},
                      {"y_m", robot.state->body_pose().position_m().y()}});
  }
  nlohmann::json score = nullptr;
  if (score_) {
    score = {{"global_reward", score_->global_reward()},
             {"pois_observed", score_->pois_observed()},
             {"pois_total", score_->pois_total()}};
  }
  return {{"sim_time_s", sim_time_s_}, {"robots", std::move(robots)}, {"score", std::move(score)}};
}

}  // namespace icosa::components::viewer
