#pragma once

#include <atomic>
#include <cstdint>
#include <map>
#include <mutex>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <vector>

#include "components/mission/mission_picture.hpp"
#include "components/runtime/component.hpp"

namespace icosa::components::mission {

// Scores a mission as it runs: at every score period of sim time (ground_truth stamps) it
// publishes mission_score: G of eq. 6.1 over the robots' current positions (sum over POIs of
// value * max(0, beta - the nearest robot's distance)) and how many POIs some robot observes
// (is strictly within beta of). Every robot on ground_truth counts, simulated or not.
//
// A repeated poi_set (a restarted POI source) changes nothing; a changed one keeps the
// first-observed times of the POIs it still holds.
//
// At shutdown, if it ran, it writes summary_file (JSON): the POIs observed and G over time, which
// POIs were ever observed and when first, and per robot the distance driven, its assignments, paths
// and replans (a path to the same end as the robot's previous one), and each POI it reached while
// assigned to it (came within beta, and when); and picture_file (PNG: obstacles, POIs, planned
// paths, driven tracks), and the timeline as <summary>_timeline.csv (time_s, pois_observed,
// pois_ever_observed, global_reward).
//
// Parameters: score_period_s 1, track_period_s 0.5 (track sampling), summary_file "",
// picture_file "" (default: summary_file with .png), world_file (obstacles for the picture),
// bounds_m [min_x, min_y, max_x, max_y] (the picture's frame; default: around everything).
class MissionScorer final : public runtime::Component {
 public:
  using Component::Component;

  // Readable from any thread while it runs.
  std::size_t pois_observed() const { return observed_.load(); }
  std::size_t pois_ever_observed() const { return ever_.load(); }
  double last_score_time_s() const { return last_score_s_.load(); }

 private:
  struct Robot {
    coordination::domains::Vec2 position;
    std::vector<coordination::domains::Vec2> track;
    double distance_m = 0.0;
    double next_track_s = 0.0;
    std::vector<std::int32_t> assignments;  // each change
    long paths = 0, replans = 0;
    std::optional<coordination::domains::Vec2> path_end;
    // Each time it came within beta of the POI it was assigned then: (poi id, sim time).
    std::vector<std::pair<std::int32_t, double>> reached;
  };
  struct Sample {
    double time_s, global_reward;
    std::size_t observed, ever;
  };

  void on_configure(runtime::Parameters& params) override;
  void on_finish() override;
  void on_state(const msg::GroundTruth& state);
  // It scores where the robots really are.
  bool observes_ground_truth() const override { return true; }
  void on_pois(const msg::PoiSet& set);
  void on_path(const msg::Path& path);
  void on_assignment(const msg::TaskAssignment& assignment);
  void score(double time_s);
  void write_summary() const;
  nlohmann::ordered_json summary_json() const;
  static nlohmann::ordered_json robot_json(std::uint32_t id, const Robot& robot);
  void write_timeline_csv() const;
  MissionDrawing drawing() const;

  double score_period_s_ = 1.0, track_period_s_ = 0.5;
  std::string summary_file_, picture_file_;
  std::optional<coordination::routing::FieldBounds> bounds_;
  std::vector<sim::world::Obstacle> obstacles_;
  std::optional<coordination::domains::PoiField> field_;
  std::vector<std::uint32_t> poi_ids_;
  std::map<std::uint32_t, Robot> robots_;
  std::map<std::uint32_t, std::vector<std::vector<coordination::domains::Vec2>>> paths_;
  std::vector<Sample> timeline_;
  std::vector<std::optional<double>> first_observed_s_;
  std::optional<msg::PoiSet> last_poi_set_;  // the latched set last applied
  double next_score_s_ = 0.0;
  std::atomic<std::size_t> observed_{0}, ever_{0};
  std::atomic<double> last_score_s_{-1.0};
  runtime::Publisher<msg::MissionScore> out_;
};

}  // namespace icosa::components::mission
