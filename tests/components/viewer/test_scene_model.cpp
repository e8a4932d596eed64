// The viewer's scene from samples: rods in the robot colour, cables coloured by tension,
// contacts, POIs and their observers, terrain and obstacles, energy, and updates of only what
// changed.
#include <gtest/gtest.h>

#include "components/viewer/foxglove/foxglove_scene.hpp"
#include "components/viewer/scene_model.hpp"

namespace icosa::components::viewer {
namespace {

msg::WorldMap map_with_one_robot() {
  msg::WorldMap map;
  map.origin_x_m(-5);
  map.origin_y_m(-5);
  map.spacing_m(1);
  map.columns(11);
  map.rows(11);
  map.heights_m().assign(121, 0.0f);
  msg::MapObstacle box;
  box.shape(0);
  box.x_m(3);
  box.size_x_m(2);
  box.size_y_m(1);
  box.top_z_m(1);
  map.obstacles().push_back(box);
  msg::MapObstacle round = box;
  round.shape(1);
  round.radius_m(0.5);
  map.obstacles().push_back(round);
  msg::RobotStructure robot;
  robot.robot_id(7);
  for (int n = 0; n < 12; ++n) robot.rod_ends()[n] = static_cast<std::uint8_t>(n);
  for (int c = 0; c < 24; ++c) {
    robot.cable_ends()[2 * c] = static_cast<std::uint8_t>(c % 12);
    robot.cable_ends()[2 * c + 1] = static_cast<std::uint8_t>((c + 5) % 12);
  }
  robot.rod_radius_m(0.02);
  robot.tension_limit_n(100);
  map.robots().push_back(robot);
  return map;
}

msg::GroundTruth state_at(double x, std::uint32_t id = 7) {
  msg::GroundTruth state;
  state.robot_id(id);
  state.stamp().sec(2);
  state.body_pose().position_m().x(x);
  state.body_velocity().linear_m_s().x(0.3);
  state.body_velocity().linear_m_s().y(0.4);
  for (int n = 0; n < 12; ++n) {
    state.rod_end_positions_m()[n].x(x + (n % 2 == 0 ? -0.8 : 0.8));
    state.rod_end_positions_m()[n].y((n / 2) * 0.1);
    state.rod_end_positions_m()[n].z(0.5);
  }
  state.rod_end_in_contact()[0] = true;
  state.rod_end_in_contact()[3] = true;
  state.rod_end_in_contact()[8] = true;
  return state;
}

const nlohmann::json* entity_named(const nlohmann::json& update, const std::string& id) {
  for (const auto& entity : update["entities"]) {
    if (entity["id"] == id) return &entity;
  }
  return nullptr;
}

TEST(SceneModel, DrawsRodsCablesByTensionAndContacts) {
  SceneModel model;
  model.on_world_map(map_with_one_robot());
  model.on_ground_truth(state_at(1.0));
  msg::MuscleState muscles;
  muscles.robot_id(7);
  muscles.tensions_n()[0] = 100;  // at the limit
  muscles.tensions_n()[1] = 0;    // slack
  model.on_muscle_state(muscles);
  const auto update = model.take_scene_update();
  ASSERT_TRUE(update);
  const nlohmann::json* robot = entity_named(*update, "robot/7");
  ASSERT_NE(robot, nullptr) << update->dump();
  ASSERT_EQ((*robot)["cylinders"].size(), 6u);
  const auto& rod = (*robot)["cylinders"][0];
  EXPECT_DOUBLE_EQ(rod["color"]["r"], foxglove::kRodColor.r);
  EXPECT_DOUBLE_EQ(rod["color"]["g"], foxglove::kRodColor.g);
  EXPECT_NEAR(rod["size"]["z"].get<double>(), 1.6, 1e-9);              // the rod's length
  EXPECT_NEAR(rod["pose"]["position"]["x"].get<double>(), 1.0, 1e-9);  // its middle
  // Rod 0 lies along x: the cylinder's z axis turns onto x (a quarter turn about y).
  EXPECT_NEAR(rod["pose"]["orientation"]["y"].get<double>(), std::sqrt(0.5), 1e-3);
  ASSERT_EQ((*robot)["lines"].size(), 1u);
  const auto& cables = (*robot)["lines"][0];
  EXPECT_EQ(cables["type"], 2);  // LINE_LIST
  ASSERT_EQ(cables["points"].size(), 48u);
  ASSERT_EQ(cables["colors"].size(), 48u);
  EXPECT_GT(cables["colors"][0]["r"].get<double>(), 0.9);  // taut: red
  EXPECT_LT(cables["colors"][0]["b"].get<double>(), 0.1);
  EXPECT_GT(cables["colors"][2]["b"].get<double>(), 0.9);  // slack: blue
  EXPECT_EQ((*robot)["spheres"].size(), 3u);               // three rod ends touch the ground
}

TEST(SceneModel, SendsOnlyWhatChanged) {
  SceneModel model;
  model.on_world_map(map_with_one_robot());
  model.on_ground_truth(state_at(0.0));
  const auto first = model.take_scene_update();
  ASSERT_TRUE(first);
  EXPECT_NE(entity_named(*first, "terrain"), nullptr);
  EXPECT_NE(entity_named(*first, "obstacles"), nullptr);
  EXPECT_FALSE(model.take_scene_update());  // nothing new
  model.on_ground_truth(state_at(0.01));    // moved less than a track step
  const auto second = model.take_scene_update();
  ASSERT_TRUE(second);
  EXPECT_EQ((*second)["entities"].size(), 1u);
  EXPECT_NE(entity_named(*second, "robot/7"), nullptr);
  model.on_ground_truth(state_at(0.5));  // a new track point too
  const auto third = model.take_scene_update();
  ASSERT_TRUE(third);
  const nlohmann::json* track = entity_named(*third, "track/7");
  ASSERT_NE(track, nullptr);
  EXPECT_EQ((*track)["lines"][0]["points"].size(), 2u);
}

TEST(SceneModel, TerrainAndObstaclesFromTheWorldMap) {
  SceneModel model;
  model.on_world_map(map_with_one_robot());
  const auto scene = model.full_scene();
  const nlohmann::json* terrain = entity_named(scene, "terrain");
  ASSERT_NE(terrain, nullptr);
  const auto& triangles = (*terrain)["triangles"][0];
  EXPECT_EQ(triangles["points"].size(), 121u);
  EXPECT_EQ(triangles["indices"].size(), 10u * 10u * 6u);
  const nlohmann::json* obstacles = entity_named(scene, "obstacles");
  ASSERT_NE(obstacles, nullptr);
  ASSERT_EQ((*obstacles)["cubes"].size(), 1u);
  ASSERT_EQ((*obstacles)["cylinders"].size(), 1u);
  EXPECT_DOUBLE_EQ((*obstacles)["cubes"][0]["size"]["x"], 2.0);
  EXPECT_DOUBLE_EQ((*obstacles)["cylinders"][0]["size"]["x"], 1.0);
}

TEST(SceneModel, KeepsOneMapPerWorld) {
  SceneModel model;
  msg::WorldMap a = map_with_one_robot();
  a.world("host/1/world_a");
  msg::WorldMap b = map_with_one_robot();
  b.world("host/2/world_b");
  b.robots()[0].robot_id(8);
  model.on_world_map(a);
  model.on_world_map(b);
  model.on_world_map(a);  // world a again: replaces its own map
  const auto scene = model.full_scene();
  const nlohmann::json* terrain = entity_named(scene, "terrain");
  ASSERT_NE(terrain, nullptr);
  EXPECT_EQ((*terrain)["triangles"].size(), 2u);  // a's and b's, once each
  model.on_ground_truth(state_at(0.0, 8));        // robot 8's cables come from b's map
  const auto update = model.take_scene_update();
  ASSERT_TRUE(update);
  const nlohmann::json* robot = entity_named(*update, "robot/8");
  ASSERT_NE(robot, nullptr);
  EXPECT_EQ((*robot)["lines"].size(), 1u);
}

TEST(SceneModel, PoisShowWhoObservesAndWhoIsAssigned) {
  SceneModel model;
  msg::PoiSet pois;
  pois.observation_radius_m(2.0);
  for (std::uint32_t i = 0; i < 2; ++i) {
    msg::Poi poi;
    poi.poi_id(i);
    poi.position_m().x(i == 0 ? 1.0 : 20.0);
    pois.pois().push_back(poi);
  }
  model.on_poi_set(pois);
  model.on_ground_truth(state_at(0.0, 4));
  msg::TaskAssignment assignment;
  assignment.robot_id(4);
  assignment.poi_id(1);
  model.on_task_assignment(assignment);
  const auto scene = model.full_scene();
  const nlohmann::json* entity = entity_named(scene, "pois");
  ASSERT_NE(entity, nullptr);
  ASSERT_EQ((*entity)["texts"].size(), 2u);
  EXPECT_EQ((*entity)["texts"][0]["text"], "POI 0 seen by 4");
  EXPECT_EQ((*entity)["texts"][1]["text"], "POI 1 (assigned 4)");
  EXPECT_GT((*entity)["spheres"][0]["color"]["g"].get<double>(), 0.8);  // observed: green
}

TEST(SceneModel, MetricsCarrySpeedEnergyAndScore) {
  SceneModel model;
  model.on_ground_truth(state_at(0.0, 2));
  msg::MuscleState muscles;
  muscles.robot_id(2);
  muscles.rest_lengths_m()[0] = 1.0;
  muscles.tensions_n()[0] = 50;
  model.on_muscle_state(muscles);
  muscles.rest_lengths_m()[0] = 0.9;  // reeled in 0.1 m at 50 N: 5 J
  model.on_muscle_state(muscles);
  muscles.rest_lengths_m()[0] = 1.0;  // let out: no work by the motor
  model.on_muscle_state(muscles);
  msg::MissionScore score;
  score.global_reward(2.5);
  score.pois_observed(3);
  score.pois_total(8);
  model.on_mission_score(score);
  const auto metrics = model.metrics();
  ASSERT_EQ(metrics["robots"].size(), 1u);
  EXPECT_NEAR(metrics["robots"][0]["speed_m_s"].get<double>(), 0.5, 1e-9);
  EXPECT_NEAR(metrics["robots"][0]["energy_j"].get<double>(), 5.0, 1e-9);
  EXPECT_EQ(metrics["score"]["pois_observed"], 3);
  EXPECT_DOUBLE_EQ(metrics["sim_time_s"], 2.0);
}

TEST(SceneModel, ClearingSendsADeleteAllAndTheWholeScene) {
  SceneModel model;
  model.on_world_map(map_with_one_robot());
  model.on_ground_truth(state_at(0.0));
  model.take_scene_update();
  model.clear_dynamic();
  const auto update = model.take_scene_update();
  ASSERT_TRUE(update);
  ASSERT_EQ((*update)["deletions"].size(), 1u);
  EXPECT_EQ((*update)["deletions"][0]["type"], 1);  // ALL
  EXPECT_NE(entity_named(*update, "terrain"), nullptr);
  EXPECT_EQ(entity_named(*update, "robot/7"), nullptr);
}

}  // namespace
}  // namespace icosa::components::viewer
