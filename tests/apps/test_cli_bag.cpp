// `icosa record`, `icosa bag info` and `icosa play` as a user runs them, against a demo
// container: counts, a recorder killed with SIGKILL, and errors.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <nlohmann/json.hpp>
#include <thread>

#include "tests/apps/cli_test_support.hpp"

namespace icosa::cli_testing {
namespace {

std::int64_t unix_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

nlohmann::json bag_info(const std::filesystem::path& bag) {
  const auto result = run_icosa({"bag", "info", bag.string(), "--json"});
  EXPECT_EQ(result.exit_code, 0) << describe(result);
  return nlohmann::json::parse(result.out);
}

std::uint64_t count_of(const nlohmann::json& info, const std::string& topic) {
  for (const auto& entry : info["topics"]) {
    if (entry["name"] == topic) return entry["count"].get<std::uint64_t>();
  }
  return 0;
}

class CliBag : public ::testing::Test {
 protected:
  void SetUp() override {
    container_ = std::make_unique<BackgroundContainer>(fixture("small_demo.yaml"));
    ASSERT_TRUE(container_->wait_until_running()) << container_->describe();
  }
  TemporaryDirectory dir_;
  std::unique_ptr<BackgroundContainer> container_;
};

TEST_F(CliBag, RecordsForADurationAndInfoCountsEveryTopic) {
  const auto bag = dir_.path() / "demo.db3";
  const auto result = run_icosa({"record", "--topics", "ground_truth", "muscle_command", "clock",
                                 "-o", bag.string(), "--duration", "3"});
  ASSERT_EQ(result.exit_code, 0) << describe(result);
  EXPECT_TRUE(contains(result.err, "record: ")) << result.err;  // progress lines
  const auto info = bag_info(bag);
  EXPECT_TRUE(info["closed"].get<bool>());
  // Three robots at 20 Hz for about 3 s; commands at 2 Hz per robot; a 20 Hz clock.
  EXPECT_GT(count_of(info, "ground_truth"), 120u);
  EXPECT_LT(count_of(info, "ground_truth"), 200u);
  EXPECT_GT(count_of(info, "muscle_command"), 10u);
  EXPECT_GT(count_of(info, "clock"), 40u);
  EXPECT_EQ(
      info["messages"].get<std::uint64_t>(),
      count_of(info, "ground_truth") + count_of(info, "muscle_command") + count_of(info, "clock"));
  EXPECT_NEAR(info["duration_s"].get<double>(), 3.0, 0.6);
  // The summary line agrees with the bag.
  EXPECT_TRUE(contains(result.out,
                       std::to_string(info["messages"].get<std::uint64_t>()) + " samples written"))
      << result.out;
  // The text form, as ros2 bag info prints it.
  const auto text = run_icosa({"bag", "info", bag.string()});
  ASSERT_EQ(text.exit_code, 0) << describe(text);
  EXPECT_TRUE(contains(text.out, "Topic: ground_truth | Type: icosa::msg::GroundTruth | Count: " +
                                     std::to_string(count_of(info, "ground_truth"))))
      << text.out;
  EXPECT_TRUE(contains(text.out, "Duration:")) << text.out;
}

TEST_F(CliBag, ARecorderKilledWithSigkillLeavesAReadableBagShortOfAtMostOneSecond) {
  const auto bag = dir_.path() / "killed.db3";
  icosa::testing::ChildProcess recorder({icosa_path(), "record", "--all", "-o", bag.string()});
  std::this_thread::sleep_for(3s);
  const std::int64_t killed_at = unix_ns();
  recorder.send_signal(SIGKILL);
  EXPECT_EQ(recorder.wait(), 128 + SIGKILL);
  const auto info = bag_info(bag);
  EXPECT_FALSE(info["closed"].get<bool>());
  EXPECT_GT(count_of(info, "ground_truth"), 60u);
  // The last stored sample arrived within a second of the kill.
  EXPECT_LT(killed_at - info["end_ns"].get<std::int64_t>(), 1'000'000'000) << info.dump();
}

TEST_F(CliBag, PlayRepublishesWhatAnotherProcessReceives) {
  const auto bag = dir_.path() / "commands.db3";
  ASSERT_EQ(
      run_icosa({"record", "--topics", "muscle_command", "-o", bag.string(), "--duration", "2"})
          .exit_code,
      0);
  ASSERT_GE(count_of(bag_info(bag), "muscle_command"), 3u);
  container_->stop(SIGINT);  // from here on only the player publishes muscle_command
  // Looping, so that however long the echo takes to discover the player, samples still come.
  icosa::testing::ChildProcess player(
      {icosa_path(), "play", bag.string(), "--loop", "--delay", "0.2"});
  const auto echo =
      run_icosa({"topic", "echo", "muscle_command", "--count", "3", "--timeout", "30"}, {}, 40s);
  EXPECT_EQ(echo.exit_code, 0) << describe(echo);
  EXPECT_TRUE(contains(echo.out, "target_rest_lengths_m")) << echo.out;
  player.send_signal(SIGINT);
  EXPECT_EQ(player.wait(), 0) << player.stderr_text();
  EXPECT_TRUE(contains(player.stdout_text(), "samples published")) << player.stdout_text();
  EXPECT_TRUE(contains(player.stderr_text(), "looping")) << player.stderr_text();
}

TEST(CliBagErrors, MistakesAreOneLineUsageErrors) {
  TemporaryDirectory dir;
  const auto missing = run_icosa({"bag", "info", (dir.path() / "none.db3").string()});
  EXPECT_EQ(missing.exit_code, 2) << describe(missing);
  EXPECT_TRUE(contains(missing.err, "none.db3: no such bag file")) << missing.err;
  const auto neither = run_icosa({"record", "-o", (dir.path() / "x.db3").string()});
  EXPECT_EQ(neither.exit_code, 2) << describe(neither);
  EXPECT_TRUE(contains(neither.err, "--topics NAME... or --all")) << neither.err;
  const auto unknown =
      run_icosa({"record", "--topics", "robot_stat", "-o", (dir.path() / "x.db3").string()});
  EXPECT_EQ(unknown.exit_code, 2) << describe(unknown);
  EXPECT_TRUE(contains(unknown.err, "no topic 'robot_stat'")) << unknown.err;
  const auto view = run_icosa({"view", "--port", "0", "--bag", (dir.path() / "none.db3").string()});
  EXPECT_EQ(view.exit_code, 2) << describe(view);
  EXPECT_TRUE(contains(view.err, "none.db3: no such bag file")) << view.err;
  const auto play = run_icosa({"play", (dir.path() / "none.db3").string()});
  EXPECT_EQ(play.exit_code, 2) << describe(play);
  EXPECT_EQ(lines_of(play.err).size(), 1u) << play.err;
}

}  // namespace
}  // namespace icosa::cli_testing
