// The router on DDS: an assignment becomes a path around the world file's obstacles and a
// goal at its first waypoint; the goal moves on as the robot reaches waypoints; straying or
// stalling plans again from where the robot is; no path is a component_status error and a
// goal where the robot stands.
#include "components/router/router_component.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>

#include "components/runtime/container.hpp"
#include "components/runtime/message_time.hpp"
#include "sim/world/world_file.hpp"
#include "tests/components/container_fixture.hpp"
#include "tests/components/runtime/probe_component.hpp"

namespace icosa::testing {
namespace {

namespace fs = std::filesystem;
using coordination::domains::Vec2;

const std::string kWorld = std::string(ICOSA_SOURCE_DIR) + "/config/worlds/poi_field.yaml";

msg::RobotState state_at(std::uint32_t id, double x, double y, double t) {
  msg::RobotState state;
  state.robot_id(id);
  state.stamp(components::runtime::to_message_time(components::runtime::from_seconds(t)));
  state.body_pose().position_m().x(x);
  state.body_pose().position_m().y(y);
  state.body_pose().orientation().w(1.0);
  return state;
}

msg::TaskAssignment assign(std::uint32_t id, std::int32_t poi) {
  msg::TaskAssignment a;
  a.robot_id(id);
  a.poi_id(poi);
  return a;
}

std::vector<Vec2> points_of(const msg::Path& path) {
  std::vector<Vec2> out;
  for (const auto& w : path.waypoints_m()) out.push_back({w.x(), w.y()});
  return out;
}

// Probes on every topic the router reads and writes, and the router itself.
class RouterTest : public ::testing::Test {
 protected:
  void start(const std::string& params, const std::vector<std::pair<double, double>>& poi_xy) {
    for (auto* c : {pois_out_.get(), states_out_.get(), assignments_out_.get(), paths_.get(),
                    goals_.get(), status_.get()}) {
      c->configure();
      c->activate();
    }
    msg::PoiSet set;
    set.observation_radius_m(2.0);
    for (std::size_t i = 0; i < poi_xy.size(); ++i) {
      msg::Poi poi;
      poi.poi_id(static_cast<std::uint32_t>(i));
      poi.position_m().x(poi_xy[i].first);
      poi.position_m().y(poi_xy[i].second);
      poi.value(1.0);
      set.pois().push_back(poi);
    }
    ASSERT_TRUE(pois().publish(set));
    container_ = std::make_unique<components::runtime::Container>(
        container_config("components:\n  - type: router\n    name: router\n    params: {" + params +
                         "}\n"),
        builtin_registry());
    container_->configure();
    container_->activate();
    router_ =
        dynamic_cast<components::router::RouterComponent*>(container_->components().front().get());
    ASSERT_NE(router_, nullptr);
    ASSERT_TRUE(wait_until(
        [&] { return states().matched_readers() >= 1 && assignments().matched_readers() >= 1; }));
  }

  Probe<msg::PoiSet>& pois() { return static_cast<Probe<msg::PoiSet>&>(*pois_out_); }
  Probe<msg::RobotState>& states() { return static_cast<Probe<msg::RobotState>&>(*states_out_); }
  Probe<msg::TaskAssignment>& assignments() {
    return static_cast<Probe<msg::TaskAssignment>&>(*assignments_out_);
  }
  Probe<msg::Path>& paths() { return static_cast<Probe<msg::Path>&>(*paths_); }
  Probe<msg::Goal>& goals() { return static_cast<Probe<msg::Goal>&>(*goals_); }
  Probe<msg::ComponentStatus>& status() {
    return static_cast<Probe<msg::ComponentStatus>&>(*status_);
  }

  void TearDown() override {
    if (container_) container_->shutdown();
  }

  components::runtime::ComponentPtr pois_out_ =
      components::runtime::make_component<Probe<msg::PoiSet>>(
          test_context("pois"), components::runtime::topics::poi_set,
          components::runtime::SubscriptionOptions{}, false);
  components::runtime::ComponentPtr states_out_ =
      components::runtime::make_component<Probe<msg::RobotState>>(
          test_context("states"), components::runtime::topics::robot_state,
          components::runtime::SubscriptionOptions{}, false);
  components::runtime::ComponentPtr assignments_out_ =
      components::runtime::make_component<Probe<msg::TaskAssignment>>(
          test_context("assignments"), components::runtime::topics::task_assignment,
          components::runtime::SubscriptionOptions{}, false);
  components::runtime::ComponentPtr paths_ = components::runtime::make_component<Probe<msg::Path>>(
      test_context("paths"), components::runtime::topics::path);
  components::runtime::ComponentPtr goals_ = components::runtime::make_component<Probe<msg::Goal>>(
      test_context("goals"), components::runtime::topics::goal);
  components::runtime::ComponentPtr status_ =
      components::runtime::make_component<Probe<msg::ComponentStatus>>(
          test_context("status"), components::runtime::topics::component_status);
  std::unique_ptr<components::runtime::Container> container_;
  components::router::RouterComponent* router_ = nullptr;
};

TEST_F(RouterTest, PlansAroundTheWallAdvancesTheGoalAndReplansWhenTheRobotStrays) {
  start("world_file: '" + kWorld + "', bounds_m: [0, 0, 30, 30], margin_m: 0.3, seed: 4",
        {{15, 3}, {26, 26}});
  // The wall at y = 8 (x 10-20) lies between (15, 15) and POI 0 at (15, 3).
  ASSERT_TRUE(states().publish(state_at(2, 15, 15, 0.0)));
  ASSERT_TRUE(assignments().publish(assign(2, 0)));
  ASSERT_TRUE(
      wait_until([&] { return paths().received_count() >= 1 && goals().received_count() >= 1; }));
  const std::vector<Vec2> path = points_of(paths().received().front());
  EXPECT_EQ(paths().received().front().robot_id(), 2u);
  ASSERT_GE(path.size(), 3u) << "a straight line would cross the wall";
  EXPECT_EQ(path.front(), (Vec2{15, 15}));
  EXPECT_EQ(path.back(), (Vec2{15, 3}));
  // An independent map of the same obstacles and inflation: every segment is clear.
  const coordination::routing::ObstacleMap& map = router_->map();
  EXPECT_NEAR(map.inflation_m(),
              coordination::routing::robot_footprint_radius(sim::world::load_world(kWorld)) + 0.3,
              1e-12);
  EXPECT_GT(map.inflation_m(), 1.0);
  EXPECT_EQ(map.obstacles().size(), 6u);
  EXPECT_TRUE(map.path_free(path));
  const msg::Goal first = goals().received().front();
  EXPECT_EQ((Vec2{first.target_m().x(), first.target_m().y()}), path[1]);
  EXPECT_DOUBLE_EQ(first.tolerance_m(),
                   0.75);  // half the waypoint tolerance: passed, not stopped at

  // At the first waypoint: the goal moves to the second.
  ASSERT_TRUE(states().publish(state_at(2, path[1].x, path[1].y, 10.0)));
  ASSERT_TRUE(wait_until([&] { return goals().received_count() >= 2; }));
  const msg::Goal second = goals().received().back();
  EXPECT_EQ((Vec2{second.target_m().x(), second.target_m().y()}), path[2]);
  EXPECT_EQ(paths().received_count(), 1u);

  // Pushed 5 m off its segment: a new path from where it is.
  const Vec2 pushed{path[1].x + (path[1].x < 15 ? -5.0 : 5.0), path[1].y};
  ASSERT_TRUE(states().publish(state_at(2, pushed.x, pushed.y, 12.0)));
  ASSERT_TRUE(wait_until([&] { return paths().received_count() >= 2; }));
  const std::vector<Vec2> again = points_of(paths().received().back());
  EXPECT_EQ(again.front(), pushed);
  EXPECT_EQ(again.back(), (Vec2{15, 3}));
  EXPECT_TRUE(map.path_free(again));

  // A new assignment: a path to the new POI.
  ASSERT_TRUE(assignments().publish(assign(2, 1)));
  ASSERT_TRUE(wait_until([&] { return paths().received_count() >= 3; }));
  EXPECT_EQ(points_of(paths().received().back()).back(), (Vec2{26, 26}));
  const auto counts = router_->counts().at(2);
  EXPECT_EQ(counts.plans, 3);
  EXPECT_EQ(counts.replans_strayed, 1);
  EXPECT_EQ(counts.replans_assignment, 1);
  EXPECT_EQ(counts.no_path, 0);
}

TEST_F(RouterTest, NoProgressForTheStatedTimePlansAgain) {
  start("world_file: '" + kWorld + "', bounds_m: [0, 0, 30, 30], no_progress_s: 5", {{26, 26}});
  ASSERT_TRUE(states().publish(state_at(0, 15, 15, 0.0)));
  ASSERT_TRUE(assignments().publish(assign(0, 0)));
  ASSERT_TRUE(wait_until([&] { return paths().received_count() >= 1; }));
  // It rocks in place: no metre of progress in 5 s of sim time.
  for (double t = 1.0; t <= 4.0; t += 1.0) ASSERT_TRUE(states().publish(state_at(0, 15.2, 15, t)));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  EXPECT_EQ(paths().received_count(), 1u);
  ASSERT_TRUE(states().publish(state_at(0, 15.1, 15.1, 5.0)));
  ASSERT_TRUE(wait_until([&] { return paths().received_count() >= 2; }))
      << "plans " << router_->counts().at(0).plans << " waypoints reached "
      << router_->counts().at(0).waypoints_reached << " path size "
      << paths().received().front().waypoints_m().size();
  EXPECT_EQ(points_of(paths().received().back()).front(), (Vec2{15.1, 15.1}));
  EXPECT_EQ(router_->counts().at(0).replans_stalled, 1);
}

TEST_F(RouterTest, NoPathIsAStatusErrorNamingRobotAndPoiAndTheRobotHolds) {
  // POI 1 inside a closed ring of walls: unreachable, though itself free.
  const fs::path world =
      fs::temp_directory_path() / ("icosa_ring_" + std::to_string(getpid()) + ".yaml");
  std::ofstream(world) << "obstacles:\n"
                          "  - box: {centre_m: [20, 24], size_m: [9, 1, 1]}\n"
                          "  - box: {centre_m: [20, 16], size_m: [9, 1, 1]}\n"
                          "  - box: {centre_m: [16, 20], size_m: [1, 9, 1]}\n"
                          "  - box: {centre_m: [24, 20], size_m: [1, 9, 1]}\n"
                          "robots:\n  - {model: superball, position_m: [5, 5, 0.7]}\n";
  start("world_file: '" + world.string() +
            "', bounds_m: [0, 0, 30, 30], robot_radius_m: 0.9, time_budget_s: 0.2",
        {{3, 3}, {20, 20}});
  ASSERT_TRUE(states().publish(state_at(4, 5, 5, 0.0)));
  ASSERT_TRUE(assignments().publish(assign(4, 1)));
  const auto error_seen = [&] {
    for (const auto& s : status().received()) {
      if (s.component_name() == "router" && s.level() == msg::StatusLevel::STATUS_ERROR)
        return true;
    }
    return false;
  };
  ASSERT_TRUE(wait_until(error_seen));
  std::string message;
  for (const auto& s : status().received()) {
    if (s.level() == msg::StatusLevel::STATUS_ERROR) message = s.message().to_string();
  }
  EXPECT_NE(message.find("robot 4"), std::string::npos) << message;
  EXPECT_NE(message.find("POI 1"), std::string::npos) << message;
  EXPECT_NE(message.find("holds"), std::string::npos) << message;
  // Held: a goal where it stands, and no path.
  ASSERT_TRUE(wait_until([&] { return goals().received_count() >= 1; }));
  const msg::Goal hold = goals().received().back();
  EXPECT_EQ(hold.target_m().x(), 5.0);
  EXPECT_EQ(hold.target_m().y(), 5.0);
  EXPECT_EQ(paths().received_count(), 0u);
  EXPECT_EQ(router_->counts().at(4).no_path, 1);
  // Reassigned to a reachable POI: a path, and the status is fine again.
  ASSERT_TRUE(assignments().publish(assign(4, 0)));
  ASSERT_TRUE(wait_until([&] { return paths().received_count() >= 1; }));
  ASSERT_TRUE(wait_until([&] {
    const auto all = status().received();
    for (auto s = all.rbegin(); s != all.rend(); ++s) {
      if (s->component_name() == "router") return s->level() == msg::StatusLevel::STATUS_OK;
    }
    return false;
  }));
  fs::remove(world);
}

// Issue 22: a poi_set from any program with observation_radius_m 1e6 made nearest_free walk
// some 1e7 rings of up to 6e7 points around a POI with no free point near it (one outside the
// field, or a NaN one). The search is bounded now and non-finite POIs are left out with a
// warning: robots sent to such POIs hold, every other robot still gets its path.
TEST_F(RouterTest, AHugeObservationRadiusOrANonFinitePoiHangsNothing) {
  auto log = components::runtime::make_component<Probe<msg::LogEntry>>(
      test_context("log"), components::runtime::topics::log);
  log->configure();
  log->activate();
  start("world_file: '" + kWorld + "', bounds_m: [0, 0, 30, 30], margin_m: 0.3", {{26, 26}});
  msg::PoiSet set;
  set.observation_radius_m(1e6);
  const double xy[4][2] = {{-5e4, 15}, {std::nan(""), 5}, {26, 26}, {15, 8}};
  for (std::uint32_t i = 0; i < 4; ++i) {
    msg::Poi poi;
    poi.poi_id(i);
    poi.position_m().x(xy[i][0]);  // 0: far outside the field; 1: NaN; 3: inside the wall
    poi.position_m().y(xy[i][1]);
    poi.value(1.0);
    set.pois().push_back(poi);
  }
  ASSERT_TRUE(pois().publish(set));
  auto& logged = static_cast<Probe<msg::LogEntry>&>(*log);
  const auto poi_warning = [&] {
    for (const auto& entry : logged.received()) {
      if (entry.component_name() == "router" && entry.level() == msg::LogLevel::LOG_WARNING &&
          entry.text().to_string().find("poi_set") != std::string::npos) {
        return entry.text().to_string();
      }
    }
    return std::string();
  };
  ASSERT_TRUE(wait_until([&] { return !poi_warning().empty(); })) << "the new poi_set is read";
  EXPECT_NE(poi_warning().find("1 of its 4 POIs"), std::string::npos) << poi_warning();
  // The robots with bad POIs first: before the fix the router never got past them.
  const std::pair<std::uint32_t, std::int32_t> robot_poi[4] = {{2, 0}, {4, 1}, {6, 2}, {8, 3}};
  for (const auto& [id, poi] : robot_poi) {
    ASSERT_TRUE(states().publish(state_at(id, 5.0 + id, 25, 0.0)));
    ASSERT_TRUE(assignments().publish(assign(id, poi)));
  }
  const auto path_of = [&](std::uint32_t id) -> std::optional<msg::Path> {
    for (const auto& p : paths().received()) {
      if (p.robot_id() == id) return p;
    }
    return std::nullopt;
  };
  ASSERT_TRUE(wait_until([&] { return path_of(6) && path_of(8); }, std::chrono::seconds(30)));
  ASSERT_TRUE(wait_until([&] {
    const auto counts = router_->counts();
    return counts.count(2) && counts.at(2).no_path >= 1 && counts.count(4) &&
           counts.at(4).no_path >= 1;
  }));
  EXPECT_EQ(points_of(*path_of(6)).back(), (Vec2{26, 26}));
  // The POI inside the wall: a free point near it, found within the field.
  const Vec2 near_wall = points_of(*path_of(8)).back();
  EXPECT_TRUE(router_->map().point_free(near_wall));
  EXPECT_LT(coordination::domains::distance(near_wall, Vec2{15, 8}), 3.0);
  EXPECT_FALSE(path_of(2)) << "no path to a POI 50 km outside the field";
  EXPECT_FALSE(path_of(4)) << "no path to a NaN POI";
}

TEST(RouterConfig, MistakesNameTheirField) {
  expect_configure_error("components:\n  - type: router\n    params: {}\n", "bounds_m",
                         "bounds_m is required");
  expect_configure_error(
      "components:\n  - type: router\n    params: {bounds_m: [0, 0, 30, 30], planner: astar}\n",
      "planner", "an unknown planner");
  expect_configure_error("components:\n  - type: router\n    params: {bounds_m: [0, 0, -1, 30]}\n",
                         "bounds_m", "max below min");
}

}  // namespace
}  // namespace icosa::testing
