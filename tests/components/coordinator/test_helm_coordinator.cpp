// The HELM coordinator on DDS: for a poi_set and robot states it publishes
// exactly one task assignment and one goal per robot, the ones the policy
// chooses, once per decision period of sim time.
#include "components/coordinator/helm_coordinator.hpp"

#include <gtest/gtest.h>

#include <unistd.h>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <random>
#include <set>
#include <thread>

#include "components/runtime/container.hpp"
#include "components/runtime/message_time.hpp"
#include "coordination/helm/helm_policy.hpp"
#include "tests/components/container_fixture.hpp"
#include "tests/components/runtime/probe_component.hpp"

namespace icosa::testing {
namespace {

namespace fs = std::filesystem;

// A policy with random weights, so different robots pick different POIs.
fs::path random_policy_file(std::size_t agents, std::uint64_t seed) {
  coordination::helm::HelmPolicy policy(coordination::helm::TaskStateSpec{}, agents,
                                        coordination::learners::SarsaParams{});
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> weight(-1.0, 1.0);
  for (std::size_t a = 0; a < agents; ++a) {
    for (double& w : policy.learner(a).weights()) w = weight(rng);
  }
  const fs::path file =
      fs::temp_directory_path() / ("icosa_helm_policy_" + std::to_string(::getpid()) + ".json");
  policy.save(file);
  return file;
}

msg::RobotState state_at(std::uint32_t id, double x, double y, double heading, double t) {
  msg::RobotState state;
  state.robot_id(id);
  state.stamp(components::runtime::to_message_time(components::runtime::from_seconds(t)));
  state.body_pose().position_m().x(x);
  state.body_pose().position_m().y(y);
  state.body_pose().position_m().z(0.75);
  state.body_pose().orientation().w(std::cos(heading / 2));
  state.body_pose().orientation().z(std::sin(heading / 2));
  return state;
}

// What a coordinator test talks through, configured and active: POIs and robot states out,
// task assignments in.
struct CoordinatorProbes {
  CoordinatorProbes() {
    for (auto* c : {poi_out.get(), state_out.get(), assignments.get()}) {
      c->configure();
      c->activate();
    }
  }
  Probe<msg::PoiSet>& pois() { return static_cast<Probe<msg::PoiSet>&>(*poi_out); }
  Probe<msg::RobotState>& states() { return static_cast<Probe<msg::RobotState>&>(*state_out); }
  Probe<msg::TaskAssignment>& assigned() {
    return static_cast<Probe<msg::TaskAssignment>&>(*assignments);
  }

  components::runtime::ComponentPtr poi_out =
      components::runtime::make_component<Probe<msg::PoiSet>>(
          test_context("pois"), components::runtime::topics::poi_set,
          components::runtime::SubscriptionOptions{}, false);
  components::runtime::ComponentPtr state_out =
      components::runtime::make_component<Probe<msg::RobotState>>(
          test_context("states"), components::runtime::topics::robot_state,
          components::runtime::SubscriptionOptions{}, false);
  components::runtime::ComponentPtr assignments =
      components::runtime::make_component<Probe<msg::TaskAssignment>>(
          test_context("assignments"), components::runtime::topics::task_assignment);
};

// A poi_set of these POIs, ids 0, 1, ...
msg::PoiSet poi_set_of(const std::vector<coordination::domains::Poi>& pois) {
  msg::PoiSet set;
  for (std::size_t i = 0; i < pois.size(); ++i) {
    msg::Poi poi;
    poi.poi_id(static_cast<std::uint32_t>(i));
    poi.position_m().x(pois[i].position.x);
    poi.position_m().y(pois[i].position.y);
    poi.value(pois[i].value);
    set.pois().push_back(poi);
  }
  return set;
}

// A started container hosting one helm_coordinator with this policy and more params.
std::unique_ptr<components::runtime::Container> started_coordinator(const fs::path& policy_file,
                                                                    const std::string& params) {
  auto container = std::make_unique<components::runtime::Container>(
      container_config("components:\n"
                       "  - type: helm_coordinator\n"
                       "    params: {policy_file: '" +
                       policy_file.string() + "', " + params + "}\n"),
      builtin_registry());
  container->configure();
  container->activate();
  return container;
}

TEST(HeadingOf, IsTheYawOfARotationAboutZ) {
  for (double h : {0.0, 0.3, -2.0, 3.0}) {
    msg::Quaternion q;
    q.w(std::cos(h / 2));
    q.z(std::sin(h / 2));
    EXPECT_NEAR(components::coordinator::heading_of(q), h, 1e-12);
  }
}

TEST(HelmCoordinator, PublishesOneAssignmentAndGoalPerRobotPerDecision) {
  const fs::path policy_file = random_policy_file(3, 11);
  CoordinatorProbes probes;
  auto goals = components::runtime::make_component<Probe<msg::Goal>>(
      test_context("goals"), components::runtime::topics::goal);
  goals->configure();
  goals->activate();
  // Four POIs with ids that are not their indices.
  const double poi_xy[4][2] = {{5, 5}, {45, 5}, {45, 45}, {5, 45}};
  msg::PoiSet set;
  set.observation_radius_m(5.0);
  std::vector<coordination::domains::Poi> pois;
  for (int i = 0; i < 4; ++i) {
    msg::Poi poi;
    poi.poi_id(static_cast<std::uint32_t>(10 + i));
    poi.position_m().x(poi_xy[i][0]);
    poi.position_m().y(poi_xy[i][1]);
    poi.value(1.0);
    set.pois().push_back(poi);
    pois.push_back(coordination::domains::Poi{{poi_xy[i][0], poi_xy[i][1]}, 1.0});
  }
  // Latched: published before the coordinator exists, it still gets it.
  ASSERT_TRUE(probes.pois().publish(set));

  components::runtime::Container container(
      container_config("components:\n"
                       "  - type: helm_coordinator\n"
                       "    params: {policy_file: '" +
                       policy_file.string() +
                       "', robot_ids: [3, 7, 8], decision_period_s: 5, "
                       "goal_tolerance_m: 1.5}\n"),
      builtin_registry());
  container.configure();
  container.activate();
  auto& states = probes.states();
  ASSERT_TRUE(wait_until([&] { return states.matched_readers() >= 1; }));

  const std::uint32_t ids[3] = {3, 7, 8};
  const sim::abstract::AbstractRobot robots[3] = {{20, 30, 0.5}, {26, 24, -2.0}, {30, 31, 2.5}};
  auto publish_round = [&](double t, int skip = -1) {
    for (int r = 0; r < 3; ++r) {
      if (r == skip) continue;
      ASSERT_TRUE(
          states.publish(state_at(ids[r], robots[r].x_m, robots[r].y_m, robots[r].heading_rad, t)));
    }
  };
  auto& assigned = probes.assigned();
  auto& aimed = static_cast<Probe<msg::Goal>&>(*goals);
  publish_round(0.0);
  ASSERT_TRUE(
      wait_until([&] { return assigned.received_count() >= 3 && aimed.received_count() >= 3; }));
  // Rounds inside the period decide nothing; a round missing a robot neither.
  publish_round(1.0);
  publish_round(4.9);
  publish_round(5.0, 1);
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  EXPECT_EQ(assigned.received_count(), 3u);
  EXPECT_EQ(aimed.received_count(), 3u);

  const auto policy = coordination::helm::HelmPolicy::load(policy_file);
  std::map<std::uint32_t, std::int32_t> expected_poi;
  std::set<std::int32_t> distinct;
  for (std::size_t r = 0; r < 3; ++r) {
    const std::size_t task = policy.choose_task(robots, pois, r);
    expected_poi[ids[r]] = static_cast<std::int32_t>(10 + task);
    distinct.insert(static_cast<std::int32_t>(task));
  }
  std::map<std::uint32_t, int> per_robot;
  for (const auto& a : assigned.received()) {
    ++per_robot[a.robot_id()];
    EXPECT_EQ(a.poi_id(), expected_poi.at(a.robot_id())) << "robot " << a.robot_id();
    EXPECT_EQ(a.stamp().sec(), 0);
  }
  EXPECT_EQ(per_robot, (std::map<std::uint32_t, int>{{3, 1}, {7, 1}, {8, 1}}));
  for (const auto& g : aimed.received()) {
    const int poi = expected_poi.at(g.robot_id()) - 10;
    EXPECT_EQ(g.target_m().x(), poi_xy[poi][0]);
    EXPECT_EQ(g.target_m().y(), poi_xy[poi][1]);
    EXPECT_EQ(g.tolerance_m(), 1.5);
  }

  // The missing robot's state completes the round at t = 5: one more decision.
  ASSERT_TRUE(
      states.publish(state_at(7, robots[1].x_m, robots[1].y_m, robots[1].heading_rad, 5.0)));
  ASSERT_TRUE(wait_until([&] { return assigned.received_count() >= 6; }));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  container.shutdown();
  EXPECT_EQ(assigned.received_count(), 6u);
  EXPECT_EQ(assigned.received().back().stamp().sec(), 5);
  fs::remove(policy_file);
  // Not a property the component must have, but the test is weak if it fails.
  EXPECT_GE(distinct.size(), 2u) << "the random policy should not send every robot to one POI";
}

TEST(HelmCoordinator, WithoutARobotListDecidesOnCompleteRounds) {
  const fs::path policy_file = random_policy_file(2, 5);
  CoordinatorProbes probes;
  ASSERT_TRUE(probes.pois().publish(poi_set_of({{{10.0, 25.0}, 0.0}, {{40.0, 25.0}, 0.0}})));
  auto container = started_coordinator(policy_file, "decision_period_s: 2");
  auto& states = probes.states();
  auto& assigned = probes.assigned();
  ASSERT_TRUE(wait_until([&] { return states.matched_readers() >= 1; }));
  auto round = [&](double t) {
    ASSERT_TRUE(states.publish(state_at(1, 20, 20, 0.0, t)));
    ASSERT_TRUE(states.publish(state_at(4, 30, 30, 1.0, t)));
  };
  round(0.5);  // the first round seen (the coordinator may start late)
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  EXPECT_EQ(assigned.received_count(), 0u) << "the round is not known to be complete yet";
  round(1.0);  // completes round 0.5: one decision for both robots
  round(1.5);
  ASSERT_TRUE(wait_until([&] { return assigned.received_count() >= 2; }));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  EXPECT_EQ(assigned.received_count(), 2u);
  round(2.0);
  round(2.5);  // completes round 2.0: the decision for t = 2
  ASSERT_TRUE(wait_until([&] { return assigned.received_count() >= 4; }));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  container->shutdown();
  const auto all = assigned.received();
  ASSERT_EQ(all.size(), 4u);
  EXPECT_NE(all[0].robot_id(), all[1].robot_id());
  EXPECT_EQ(all[0].stamp().sec(), 0);
  EXPECT_EQ(all[3].stamp().sec(), 2);
  fs::remove(policy_file);
}

// A tumbling robot's body yaw says nothing about where it rolls: the coordinator takes the
// direction it moved since the last decision as its heading.
TEST(HelmCoordinator, TheHeadingIsTheDirectionOfMotionNotTheBodyYaw) {
  const std::vector<coordination::domains::Poi> pois = {
      {{5, 5}, 1.0}, {{45, 5}, 1.0}, {{45, 45}, 1.0}, {{5, 45}, 1.0}};
  // A policy for which a robot at (20, 35) heading +y (its motion) picks another POI than
  // heading +x (its yaw, 0): otherwise the test could not tell them apart.
  std::uint64_t seed = 1;
  std::size_t by_motion = 0;
  for (;; ++seed) {
    ASSERT_LT(seed, 200u) << "no policy tells the headings apart";
    const fs::path file = random_policy_file(1, seed);
    const auto policy = coordination::helm::HelmPolicy::load(file);
    fs::remove(file);
    const std::vector<sim::abstract::AbstractRobot> moving{{20, 35, std::numbers::pi / 2}};
    const std::vector<sim::abstract::AbstractRobot> yawed{{20, 35, 0.0}};
    by_motion = policy.choose_task(moving, pois, 0);
    if (by_motion != policy.choose_task(yawed, pois, 0)) break;
  }
  const fs::path policy_file = random_policy_file(1, seed);
  CoordinatorProbes probes;
  ASSERT_TRUE(probes.pois().publish(poi_set_of(pois)));
  auto container = started_coordinator(policy_file, "robot_ids: [2], decision_period_s: 5");
  auto& states = probes.states();
  auto& assigned = probes.assigned();
  ASSERT_TRUE(wait_until([&] { return states.matched_readers() >= 1; }));
  // Body yaw 0 throughout; the robot moves from (20, 30) to (20, 35): along +y.
  ASSERT_TRUE(states.publish(state_at(2, 20, 30, 0.0, 0.0)));
  ASSERT_TRUE(wait_until([&] { return assigned.received_count() >= 1; }));
  ASSERT_TRUE(states.publish(state_at(2, 20, 35, 0.0, 5.0)));
  ASSERT_TRUE(wait_until([&] { return assigned.received_count() >= 2; }));
  container->shutdown();
  EXPECT_EQ(assigned.received().back().poi_id(), static_cast<std::int32_t>(by_motion));
  fs::remove(policy_file);
}

// The stamps of the assignments received so far, in order of arrival.
std::vector<double> assignment_stamps(Probe<msg::TaskAssignment>& assigned) {
  std::vector<double> out;
  for (const auto& a : assigned.received())
    out.push_back(components::runtime::seconds_of(a.stamp()));
  return out;
}

// The warnings `component` logged (each report() is logged too; the log topic keeps every
// line, where component_status keeps only the latest).
std::vector<std::string> warnings_of(Probe<msg::LogEntry>& log, const std::string& component) {
  std::vector<std::string> out;
  for (const auto& entry : log.received()) {
    if (entry.component_name() == component && entry.level() == msg::LogLevel::LOG_WARNING) {
      out.push_back(entry.text().to_string());
    }
  }
  return out;
}

// Issue 22: a robot_state stamped 2^31 s (any program can send one) made the decision loop
// step period by period up to it: with decision_period_s 0.001, some 2e12 times. Such a stamp
// is now off the timeline and dropped, and the coordinator keeps deciding at every period.
TEST(HelmCoordinator, AForeignFarFutureStampIsDroppedAndDecisionsKeepTheirRate) {
  const fs::path policy_file = random_policy_file(2, 3);
  CoordinatorProbes probes;
  auto log = components::runtime::make_component<Probe<msg::LogEntry>>(
      test_context("log"), components::runtime::topics::log);
  log->configure();
  log->activate();
  ASSERT_TRUE(probes.pois().publish(poi_set_of({{{10.0, 25.0}, 1.0}, {{40.0, 25.0}, 1.0}})));
  auto container = started_coordinator(policy_file, "robot_ids: [3, 7], decision_period_s: 0.001");
  const auto& coordinator =
      dynamic_cast<const components::coordinator::HelmCoordinator&>(*container->components()[0]);
  auto& states = probes.states();
  auto& assigned = probes.assigned();
  ASSERT_TRUE(wait_until([&] { return states.matched_readers() >= 1; }));
  // One round per millisecond of sim time: one decision each.
  for (int k = 0; k < 6; ++k) {
    const double t = 0.001 * k;
    ASSERT_TRUE(states.publish(state_at(3, 20, 20, 0.0, t)));
    if (k == 2) {  // robot 3 again, from another program: stamped 2^31 - 1 s
      msg::RobotState forged = state_at(3, 20, 20, 0.0, 0.0);
      forged.stamp().sec(2147483647);
      ASSERT_TRUE(states.publish(forged));
    }
    if (k == 3) {  // robot 7 with a NaN position
      ASSERT_TRUE(states.publish(state_at(7, std::nan(""), 30, 1.0, t)));
    }
    ASSERT_TRUE(states.publish(state_at(7, 30, 30, 1.0, t)));
    // Round by round (the first also waits for the latched poi_set to arrive).
    ASSERT_TRUE(wait_until([&] { return assigned.received_count() >= 2u * (k + 1); }))
        << assigned.received_count() << " assignments after round " << k;
  }
  EXPECT_TRUE(wait_until([&] { return coordinator.dropped_states() == 2; }))
      << coordinator.dropped_states();
  auto& logged = static_cast<Probe<msg::LogEntry>&>(*log);
  EXPECT_TRUE(wait_until([&] { return warnings_of(logged, "helm_coordinator").size() >= 2; }));
  container->shutdown();
  const auto warnings = warnings_of(logged, "helm_coordinator");
  const auto stamps = assignment_stamps(assigned);
  ASSERT_EQ(stamps.size(), 12u);
  for (std::size_t i = 0; i < stamps.size(); ++i) {
    EXPECT_NEAR(stamps[i], 0.001 * static_cast<double>(i / 2), 1e-9) << "assignment " << i;
  }
  EXPECT_EQ(coordinator.decisions(), 6);
  ASSERT_EQ(warnings.size(), 2u) << "one per robot";
  EXPECT_NE(warnings[0].find("robot 3"), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[0].find("2147483647"), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[1].find("robot 7"), std::string::npos) << warnings[1];
  EXPECT_NE(warnings[1].find("finite"), std::string::npos) << warnings[1];
  fs::remove(policy_file);
}

// Issue 22: one foreign state stamped before the current round used to reset the rounds (an
// extra decision for time 0). It is dropped now; only kOutlierRun such states in a row (the
// world really went back) start the rounds over.
TEST(HelmCoordinator, AForeignOldStampDoesNotResetTheRoundsButAWorldResetDoes) {
  static_assert(components::coordinator::HelmCoordinator::kOutlierRun == 5,
                "the rounds below count on 5");
  const fs::path policy_file = random_policy_file(2, 9);
  CoordinatorProbes probes;
  ASSERT_TRUE(probes.pois().publish(poi_set_of({{{10.0, 25.0}, 1.0}, {{40.0, 25.0}, 1.0}})));
  auto container = started_coordinator(policy_file, "robot_ids: [3, 7], decision_period_s: 5");
  auto& states = probes.states();
  auto& assigned = probes.assigned();
  ASSERT_TRUE(wait_until([&] { return states.matched_readers() >= 1; }));
  const auto round = [&](double t) {
    ASSERT_TRUE(states.publish(state_at(3, 20, 20, 0.0, t)));
    ASSERT_TRUE(states.publish(state_at(7, 30, 30, 1.0, t)));
  };
  round(0.0);  // decides for 0 (once the latched poi_set is in)
  ASSERT_TRUE(wait_until([&] { return assigned.received_count() >= 2; }));
  round(5.0);  // decides for 5
  ASSERT_TRUE(wait_until([&] { return assigned.received_count() >= 4; }));
  round(6.0);
  ASSERT_TRUE(states.publish(state_at(3, 20, 20, 0.0, 1.0)));  // foreign: before the round at 5
  round(7.0);
  round(10.0);  // decides for 10
  ASSERT_TRUE(wait_until([&] { return assigned.received_count() >= 6; }));
  // The world goes back to 0: the fifth state in a row off the timeline starts over, and
  // the round it completes is decided, for time 0.
  round(0.0);
  round(0.1);
  round(0.2);
  ASSERT_TRUE(wait_until([&] { return assigned.received_count() >= 8; }));
  round(0.3);  // within the period: nothing more to decide (and nothing sent to wait for)
  round(5.0);  // decides for 5
  ASSERT_TRUE(wait_until([&] { return assigned.received_count() >= 10; }));
  container->shutdown();
  const std::vector<double> expected = {0, 0, 5, 5, 10, 10, 0, 0, 5, 5};
  EXPECT_EQ(assignment_stamps(assigned), expected);
  fs::remove(policy_file);
}

// The first state has nothing to be compared with: a forged one stamped 2^31 s, seen first,
// used to hold every later round back for good (none was ever newer). The real states that
// follow are off its timeline, and kOutlierRun of them in a row start the rounds over.
TEST(HelmCoordinator, AForgedFirstStampIsLeftBehindByTheRealStates) {
  const fs::path policy_file = random_policy_file(2, 5);
  CoordinatorProbes probes;
  ASSERT_TRUE(probes.pois().publish(poi_set_of({{{10.0, 25.0}, 0.0}, {{40.0, 25.0}, 0.0}})));
  auto container = started_coordinator(policy_file, "decision_period_s: 2");
  auto& states = probes.states();
  auto& assigned = probes.assigned();
  ASSERT_TRUE(wait_until([&] { return states.matched_readers() >= 1; }));
  msg::RobotState forged = state_at(1, 20, 20, 0.0, 0.0);
  forged.stamp().sec(2147483647);
  ASSERT_TRUE(states.publish(forged));
  // Rounds of the real robots 1 and 4, one every 0.5 s of sim time, until one is decided.
  double t = 0.0;
  const auto decided = [&] { return assigned.received_count() >= 2; };
  for (; t < 20.0 && !decided(); t += 0.5) {
    ASSERT_TRUE(states.publish(state_at(1, 20, 20, 0.0, t)));
    ASSERT_TRUE(states.publish(state_at(4, 30, 30, 1.0, t)));
    wait_until(decided, std::chrono::milliseconds(200));
  }
  ASSERT_TRUE(decided()) << "no decision by t = " << t << " s";
  container->shutdown();
  for (const double stamp : assignment_stamps(assigned)) EXPECT_LT(stamp, 20.0);
  fs::remove(policy_file);
}

TEST(HelmCoordinator, MissingPolicyFileIsAClearError) {
  for (const std::string& params : {std::string("{decision_period_s: 5}"),
                                    std::string("{policy_file: /nonexistent/helm.json}")}) {
    components::runtime::Container container(
        container_config("components:\n  - type: helm_coordinator\n    params: " + params + "\n"),
        builtin_registry());
    try {
      container.configure();
      ADD_FAILURE() << params << " was accepted";
    } catch (const sim::config::ConfigError& error) {
      const std::string what = error.what();
      EXPECT_NE(what.find("policy_file"), std::string::npos) << what;
      EXPECT_NE(what.find("icosa learn coordinate"), std::string::npos) << what;
      if (params.find("nonexistent") != std::string::npos) {
        EXPECT_NE(what.find("/nonexistent/helm.json"), std::string::npos) << what;
      }
    }
  }
}

TEST(HelmCoordinator, MalformedPolicyFileIsAConfigError) {
  const fs::path file =
      fs::temp_directory_path() / ("icosa_bad_policy_" + std::to_string(::getpid()) + ".json");
  {
    std::ofstream out(file);
    out << "{\"kind\": \"something_else\"}";
  }
  components::runtime::Container container(
      container_config("components:\n  - type: helm_coordinator\n"
                       "    params: {policy_file: '" +
                       file.string() + "'}\n"),
      builtin_registry());
  EXPECT_THROW(container.configure(), sim::config::ConfigError);
  fs::remove(file);
}

}  // namespace
}  // namespace icosa::testing
