#include "components/mission/mission_scorer.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "components/runtime/message_time.hpp"
#include "sim/config/atomic_file.hpp"
#include "sim/world/world_file.hpp"

namespace icosa::components::mission {
namespace {

using coordination::domains::Vec2;
constexpr double kTimeEpsilonS = 1e-9;

// Around everything drawn (when no bounds_m is given).
coordination::routing::FieldBounds bounds_around(const MissionDrawing& drawing) {
  coordination::routing::FieldBounds b{1e300, 1e300, -1e300, -1e300};
  const auto grow = [&b](Vec2 p) {
    b = {std::min(b.min_x, p.x - 2), std::min(b.min_y, p.y - 2), std::max(b.max_x, p.x + 2),
         std::max(b.max_y, p.y + 2)};
  };
  for (const auto& poi : drawing.pois) grow(poi.position);
  for (const auto& [id, track] : drawing.tracks)
    for (const Vec2& p : track) grow(p);
  for (const auto& o : drawing.obstacles) grow({o.x_m, o.y_m});
  if (b.max_x <= b.min_x) b = {0, 0, 1, 1};
  return b;
}

}  // namespace

void MissionScorer::on_configure(runtime::Parameters& params) {
  score_period_s_ = params.get_in_range("score_period_s", 1.0, 1e-3, 1e6);
  track_period_s_ = params.get_in_range("track_period_s", 0.5, 1e-3, 1e6);
  summary_file_ = params.get<std::string>("summary_file", "");
  picture_file_ = params.get<std::string>("picture_file", "");
  if (picture_file_.empty() && !summary_file_.empty()) {
    picture_file_ = std::filesystem::path(summary_file_).replace_extension(".png").string();
  }
  const auto world_file = params.get_input_file("world_file");
  if (!world_file.empty()) {
    obstacles_ = sim::world::world_obstacles(sim::world::load_world(world_file));
  }
  const auto bounds = params.get<std::vector<double>>("bounds_m", {});
  if (!bounds.empty()) {
    if (bounds.size() != 4 || !(bounds[2] > bounds[0]) || !(bounds[3] > bounds[1])) {
      params.fields()
          .child("bounds_m")
          .fail("needs [min_x, min_y, max_x, max_y] with max above min");
    }
    bounds_ = coordination::routing::FieldBounds{bounds[0], bounds[1], bounds[2], bounds[3]};
  }
  out_ = create_publisher(runtime::topics::mission_score);
  create_subscription(runtime::topics::poi_set, [this](const msg::PoiSet& s) { on_pois(s); });
  create_subscription(runtime::topics::ground_truth,
                      [this](const msg::GroundTruth& s) { on_state(s); });
  create_subscription(runtime::topics::path, [this](const msg::Path& p) { on_path(p); });
  create_subscription(runtime::topics::task_assignment,
                      [this](const msg::TaskAssignment& a) { on_assignment(a); });
}

void MissionScorer::on_pois(const msg::PoiSet& set) {
  // poi_set is latched: a restarted POI source sends it again. The same set changes nothing;
  // a changed set keeps the first-observed times of the POIs it still holds (by id).
  if (last_poi_set_ && *last_poi_set_ == set) return;
  last_poi_set_ = set;
  std::vector<coordination::domains::Poi> pois;
  std::vector<std::uint32_t> ids;
  std::vector<std::optional<double>> first;
  for (const msg::Poi& poi : set.pois()) {
    pois.push_back({{poi.position_m().x(), poi.position_m().y()}, poi.value()});
    ids.push_back(poi.poi_id());
    const auto known = std::find(poi_ids_.begin(), poi_ids_.end(), poi.poi_id());
    first.push_back(known == poi_ids_.end() ? std::nullopt
                                            : first_observed_s_[known - poi_ids_.begin()]);
  }
  field_.emplace(std::move(pois), set.observation_radius_m());
  poi_ids_ = std::move(ids);
  first_observed_s_ = std::move(first);
}

void MissionScorer::on_state(const msg::GroundTruth& state) {
  const double t = runtime::seconds_of(state.stamp());
  // A state past the score time: the round of states before it is complete. Score times
  // with no states at all (the scorer started late, a pause) are skipped, not filled in.
  if (t > next_score_s_ + 2.0 * score_period_s_) {
    next_score_s_ = score_period_s_ * std::floor((t - kTimeEpsilonS) / score_period_s_);
  }
  while (field_ && t > next_score_s_ + kTimeEpsilonS && !robots_.empty()) {
    score(next_score_s_);
    next_score_s_ += score_period_s_;
  }
  const Vec2 at{state.body_pose().position_m().x(), state.body_pose().position_m().y()};
  auto [entry, fresh] = robots_.try_emplace(state.robot_id());
  Robot& robot = entry->second;
  if (!fresh) robot.distance_m += coordination::domains::distance(robot.position, at);
  robot.position = at;
  if (t + kTimeEpsilonS >= robot.next_track_s) {
    robot.track.push_back(at);
    robot.next_track_s = t + track_period_s_;
  }
}

void MissionScorer::on_path(const msg::Path& path) {
  if (path.waypoints_m().empty()) return;
  std::vector<Vec2> waypoints;
  for (const auto& w : path.waypoints_m()) waypoints.push_back({w.x(), w.y()});
  Robot& robot = robots_[path.robot_id()];
  ++robot.paths;
  if (robot.path_end && *robot.path_end == waypoints.back()) ++robot.replans;
  robot.path_end = waypoints.back();
  paths_[path.robot_id()].push_back(std::move(waypoints));
}

void MissionScorer::on_assignment(const msg::TaskAssignment& assignment) {
  Robot& robot = robots_[assignment.robot_id()];
  if (robot.assignments.empty() || robot.assignments.back() != assignment.poi_id()) {
    robot.assignments.push_back(assignment.poi_id());
  }
}

void MissionScorer::score(double time_s) {
  std::vector<Vec2> agents;
  for (const auto& [id, robot] : robots_) agents.push_back(robot.position);
  const double g = field_->global_reward(agents);
  const std::size_t observed = field_->pois_observed(agents);
  std::size_t ever = 0;
  for (std::size_t p = 0; p < poi_ids_.size(); ++p) {
    if (!first_observed_s_[p] && field_->poi_observation(p, agents) > 0.0)
      first_observed_s_[p] = time_s;
    ever += first_observed_s_[p] ? 1 : 0;
  }
  for (auto& [id, robot] : robots_) {
    if (robot.assignments.empty() || robot.assignments.back() < 0) continue;
    const std::int32_t poi = robot.assignments.back();
    if (!robot.reached.empty() && robot.reached.back().first == poi) continue;
    const auto index = std::find(poi_ids_.begin(), poi_ids_.end(), static_cast<std::uint32_t>(poi));
    if (index == poi_ids_.end()) continue;
    const Vec2 at = field_->pois()[static_cast<std::size_t>(index - poi_ids_.begin())].position;
    if (coordination::domains::distance(robot.position, at) < field_->beta())
      robot.reached.push_back({poi, time_s});
  }
  timeline_.push_back({time_s, g, observed, ever});
  observed_.store(observed);
  ever_.store(ever);
  last_score_s_.store(time_s);
  msg::MissionScore out;
  out.stamp(runtime::to_message_time(runtime::from_seconds(time_s)));
  out.global_reward(g);
  out.pois_observed(static_cast<std::uint32_t>(observed));
  out.pois_total(static_cast<std::uint32_t>(poi_ids_.size()));
  out_.publish(out);
}

void MissionScorer::on_finish() {
  if (!summary_file_.empty()) write_summary();
}

void MissionScorer::write_summary() const {
  sim::config::write_file_atomically(summary_file_, summary_json().dump(2) + "\n");
  write_timeline_csv();
  log("summary written to " + summary_file_);
  if (picture_file_.empty()) return;
  const std::string problem =
      draw_mission(picture_file_, drawing(),
                   "POIs observed at the end: " +
                       std::to_string(timeline_.empty() ? 0 : timeline_.back().observed) + " of " +
                       std::to_string(poi_ids_.size()));
  log(problem.empty() ? "picture written to " + picture_file_ : "no picture: " + problem);
}

nlohmann::ordered_json MissionScorer::summary_json() const {
  nlohmann::ordered_json summary;
  summary["pois_total"] = poi_ids_.size();
  summary["observation_radius_m"] = field_ ? field_->beta() : 0.0;
  summary["end_time_s"] = timeline_.empty() ? 0.0 : timeline_.back().time_s;
  summary["pois_observed_at_end"] = timeline_.empty() ? 0 : timeline_.back().observed;
  summary["pois_ever_observed"] = ever_.load();
  summary["global_reward_at_end"] = timeline_.empty() ? 0.0 : timeline_.back().global_reward;
  nlohmann::ordered_json first = nlohmann::ordered_json::array();
  for (std::size_t p = 0; p < poi_ids_.size(); ++p) {
    first.push_back(
        {{"poi_id", poi_ids_[p]},
         {"first_observed_s", first_observed_s_[p] ? nlohmann::ordered_json(*first_observed_s_[p])
                                                   : nlohmann::ordered_json(nullptr)}});
  }
  summary["pois"] = first;
  nlohmann::ordered_json robots = nlohmann::ordered_json::array();
  double total_distance = 0.0;
  long total_replans = 0;
  for (const auto& [id, robot] : robots_) {
    robots.push_back(robot_json(id, robot));
    total_distance += robot.distance_m;
    total_replans += robot.replans;
  }
  summary["distance_m"] = total_distance;
  summary["replans"] = total_replans;
  summary["robots"] = robots;
  nlohmann::ordered_json timeline = nlohmann::ordered_json::array();
  for (const Sample& s : timeline_) {
    timeline.push_back(
        {{"time_s", s.time_s}, {"pois_observed", s.observed}, {"global_reward", s.global_reward}});
  }
  summary["timeline"] = timeline;
  return summary;
}

nlohmann::ordered_json MissionScorer::robot_json(std::uint32_t id, const Robot& robot) {
  nlohmann::ordered_json reached = nlohmann::ordered_json::array();
  for (const auto& [poi, time_s] : robot.reached) {
    reached.push_back({{"poi", poi}, {"time_s", time_s}});
  }
  return {{"robot_id", id},
          {"distance_m", robot.distance_m},
          {"end_m", {robot.position.x, robot.position.y}},
          {"assignments", robot.assignments},
          {"paths", robot.paths},
          {"replans", robot.replans},
          {"reached_assigned", reached}};
}

void MissionScorer::write_timeline_csv() const {
  // The timeline as CSV too, for plots and spreadsheets.
  std::string csv = "time_s,pois_observed,pois_ever_observed,global_reward\n";
  for (const Sample& sample : timeline_) {
    csv += fmt::format("{},{},{},{}\n", sample.time_s, sample.observed, sample.ever,
                       sample.global_reward);
  }
  sim::config::write_file_atomically(
      std::filesystem::path(summary_file_).replace_extension("").string() + "_timeline.csv", csv);
}

MissionDrawing MissionScorer::drawing() const {
  MissionDrawing drawing;
  drawing.obstacles = obstacles_;
  drawing.paths = paths_;
  for (const auto& [id, robot] : robots_) drawing.tracks[id] = robot.track;
  if (field_) {
    drawing.pois = field_->pois();
    drawing.observation_radius_m = field_->beta();
  }
  drawing.bounds = bounds_ ? *bounds_ : bounds_around(drawing);
  return drawing;
}

}  // namespace icosa::components::mission
