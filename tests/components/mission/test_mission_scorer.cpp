// The mission scorer on DDS against inputs that repeat or fail: a re-sent (latched) poi_set
// changes nothing, a changed one keeps what was observed of the POIs it still holds; a
// container whose start fails leaves an earlier summary untouched.
#include "components/mission/mission_scorer.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "components/runtime/message_time.hpp"
#include "tests/components/container_fixture.hpp"
#include "tests/components/runtime/probe_component.hpp"

namespace icosa::testing {
namespace {

namespace fs = std::filesystem;

msg::PoiSet poi_set(const std::vector<std::pair<double, double>>& xy) {
  msg::PoiSet set;
  set.observation_radius_m(2.0);
  for (std::size_t i = 0; i < xy.size(); ++i) {
    msg::Poi poi;
    poi.poi_id(static_cast<std::uint32_t>(i));
    poi.position_m().x(xy[i].first);
    poi.position_m().y(xy[i].second);
    poi.value(1.0);
    set.pois().push_back(poi);
  }
  return set;
}

msg::GroundTruth state_at(double x, double t) {
  msg::GroundTruth state;
  state.robot_id(1);
  state.stamp(components::runtime::to_message_time(components::runtime::from_seconds(t)));
  state.body_pose().position_m().x(x);
  state.body_pose().orientation().w(1.0);
  return state;
}

std::string read_text(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

class ScorerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    for (auto* c : {pois_.get(), states_.get(), scores_.get()}) {
      c->configure();
      c->activate();
    }
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  Probe<msg::PoiSet>& pois() { return static_cast<Probe<msg::PoiSet>&>(*pois_); }
  Probe<msg::GroundTruth>& states() { return static_cast<Probe<msg::GroundTruth>&>(*states_); }
  Probe<msg::MissionScore>& scores() { return static_cast<Probe<msg::MissionScore>&>(*scores_); }

  // Publishes the robot at x for sim times [from, to) every 0.5 s.
  void drive(double x, double from, double to) {
    for (double t = from; t < to; t += 0.5) ASSERT_TRUE(states().publish(state_at(x, t)));
  }

  components::runtime::ComponentPtr pois_ = components::runtime::make_component<Probe<msg::PoiSet>>(
      test_context("pois"), components::runtime::topics::poi_set,
      components::runtime::SubscriptionOptions{}, false);
  components::runtime::ComponentPtr states_ =
      components::runtime::make_component<Probe<msg::GroundTruth>>(
          test_context("states"), components::runtime::topics::ground_truth,
          components::runtime::SubscriptionOptions{}, false);
  components::runtime::ComponentPtr scores_ =
      components::runtime::make_component<Probe<msg::MissionScore>>(
          test_context("scores"), components::runtime::topics::mission_score);
  const fs::path dir_ =
      fs::temp_directory_path() / ("icosa_scorer_test_" + std::to_string(::getpid()));
};

TEST_F(ScorerTest, AResentPoiSetKeepsWhatWasObserved) {
  const auto summary = dir_ / "summary.json";
  components::runtime::Container container(
      container_config("components:\n  - type: mission_scorer\n    name: scorer\n    params: "
                       "{summary_file: '" +
                       summary.string() + "', picture_file: '" + (dir_ / "p.png").string() +
                       "'}\n"),
      builtin_registry());
  container.configure();
  container.activate();
  auto* scorer =
      dynamic_cast<components::mission::MissionScorer*>(container.components().front().get());
  ASSERT_NE(scorer, nullptr);
  ASSERT_TRUE(wait_until([&] { return states().matched_readers() >= 1; }));
  ASSERT_TRUE(wait_until([&] { return pois().matched_readers() >= 1; }));
  const msg::PoiSet two = poi_set({{0, 0}, {10, 0}});
  ASSERT_TRUE(pois().publish(two));
  drive(0.0, 0.5, 3.0);  // at POI 0
  ASSERT_TRUE(wait_until([&] { return scorer->pois_ever_observed() == 1; }));

  // The POI source restarts and sends the same set, then one with a third POI: the scorer
  // sees both in order (one reliable writer), the second shows as pois_total 3.
  ASSERT_TRUE(pois().publish(two));
  ASSERT_TRUE(pois().publish(poi_set({{0, 0}, {10, 0}, {20, 0}})));
  drive(10.0, 3.0, 8.0);  // at POI 1
  ASSERT_TRUE(wait_until([&] {
    const auto got = scores().received();
    return !got.empty() && got.back().pois_total() == 3 && scorer->last_score_time_s() >= 6.0;
  }));
  EXPECT_EQ(scorer->pois_ever_observed(), 2u) << "POI 0 was observed before the re-send";
  container.shutdown();

  const auto json = nlohmann::json::parse(read_text(summary));
  EXPECT_EQ(json["pois_total"], 3);
  EXPECT_EQ(json["pois_ever_observed"], 2);
  ASSERT_EQ(json["pois"].size(), 3u);
  ASSERT_TRUE(json["pois"][0]["first_observed_s"].is_number()) << json["pois"].dump();
  EXPECT_LT(json["pois"][0]["first_observed_s"].get<double>(), 3.0)
      << "the first observation of POI 0 was rewritten";
  EXPECT_TRUE(json["pois"][2]["first_observed_s"].is_null());
}

// A typo in a component after the scorer: the start fails as a whole and the scorer, which
// never ran, must not replace the last run's summary with an empty one.
TEST_F(ScorerTest, AFailedStartLeavesTheLastSummaryAlone) {
  const auto summary = dir_ / "summary.json";
  const std::string last_run = R"({"pois_total": 8, "pois_ever_observed": 3})";
  std::ofstream(summary) << last_run;
  components::runtime::Container container(
      container_config("components:\n  - type: mission_scorer\n    name: scorer\n    params: "
                       "{summary_file: '" +
                       summary.string() +
                       "'}\n  - type: clock_source\n    name: clock\n    params: {rate_hzz: 5}\n"),
      builtin_registry());
  EXPECT_THROW(container.configure(), sim::config::ConfigError);
  container.shutdown();
  EXPECT_EQ(read_text(summary), last_run);
  EXPECT_FALSE(fs::exists(dir_ / "summary.png"));
  EXPECT_FALSE(fs::exists(dir_ / "summary_timeline.csv"));
}

}  // namespace
}  // namespace icosa::testing
