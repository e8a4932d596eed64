// Bags as untrusted input, played and inspected by the real `icosa` binary: timestamps that
// jump (far in the future, before the epoch, rows out of order), samples that do not decode,
// topics icosa cannot play, and broken tables. Each bag is written by BagWriter and then
// damaged with raw SQL, as a bad disk, a foreign tool or a hand edit would leave it.
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <chrono>
#include <cstdint>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "components/recorder/bag_writer.hpp"
#include "components/recorder/raw_sample_codec.hpp"
#include "tests/apps/cli_test_support.hpp"

namespace icosa::cli_testing {
namespace {

using Clock = std::chrono::steady_clock;
constexpr std::int64_t kMs = 1'000'000;
constexpr std::int64_t kInt64Max = std::numeric_limits<std::int64_t>::max();
constexpr std::int64_t kInt64Min = std::numeric_limits<std::int64_t>::min();

std::int64_t unix_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

// Runs SQL on a bag file.
void run_sql(const std::filesystem::path& bag, const std::string& statements) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(bag.c_str(), &db), SQLITE_OK);
  char* error = nullptr;
  const int result = sqlite3_exec(db, statements.c_str(), nullptr, nullptr, &error);
  EXPECT_EQ(result, SQLITE_OK) << (error != nullptr ? error : "") << " in: " << statements;
  sqlite3_free(error);
  sqlite3_close(db);
}

std::vector<std::uint8_t> state_cdr(int face) {
  static components::recorder::RawSampleCodec codec(
      *components::runtime::find_topic("ground_truth"));
  msg::GroundTruth state;
  state.robot_id(1);
  state.base_face(static_cast<std::int16_t>(face));
  const auto bytes = codec.serialize(&state);
  return {bytes.begin(), bytes.end()};
}

std::vector<std::uint8_t> goal_cdr() {
  static components::recorder::RawSampleCodec codec(*components::runtime::find_topic("goal"));
  msg::Goal goal;
  goal.robot_id(2);
  const auto bytes = codec.serialize(&goal);
  return {bytes.begin(), bytes.end()};
}

// ground_truth samples at these receive times, as rows in this order.
void write_state_bag(const std::filesystem::path& bag, const std::vector<std::int64_t>& times) {
  components::recorder::BagWriter writer(bag);
  const auto id = writer.add_topic({0, "ground_truth", "icosa::msg::GroundTruth", "cdr", ""});
  for (std::size_t i = 0; i < times.size(); ++i) {
    writer.write(id, times[i], state_cdr(static_cast<int>(i)));
  }
  writer.close();
}

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// Recreates a table without its NOT NULL constraints (a bag from a tool that does not keep
// rosbag2's schema), so that a test can store NULLs in it.
void drop_not_null(const std::filesystem::path& bag) {
  run_sql(bag,
          "CREATE TABLE m2(id INTEGER PRIMARY KEY, topic_id INTEGER, timestamp INTEGER, data "
          "BLOB); INSERT INTO m2 SELECT * FROM messages; DROP TABLE messages; "
          "ALTER TABLE m2 RENAME TO messages; "
          "CREATE INDEX timestamp_idx ON messages (timestamp ASC);"
          "CREATE TABLE t2(id INTEGER PRIMARY KEY, name TEXT, type TEXT, serialization_format "
          "TEXT, offered_qos_profiles TEXT); INSERT INTO t2 SELECT * FROM topics; "
          "DROP TABLE topics; ALTER TABLE t2 RENAME TO topics;");
}

TEST(PlayBadBags, HugeTimestampsPlayToTheEndPromptlyWithTheirGapsShortened) {
  TemporaryDirectory dir;
  const auto bag = dir.path() / "huge.db3";
  const std::int64_t now = unix_ns();
  std::vector<std::int64_t> times;
  for (int i = 0; i < 10; ++i) times.push_back(now + i * 10 * kMs);  // 90 ms of real data
  times.push_back(kInt64Max);                  // the end of int64 time (year 2262)
  times.push_back(1'000'000'000'000'000'000);  // 1e18 ns: 2001, decades before the rest
  write_state_bag(bag, times);

  // Before: the player waited 23 years for the first real sample (and 240 for the last), at
  // "100 %". Now each gap longer than --max-gap (10 s) plays as 10 s: at rate 20, 1 s in all.
  const auto start = Clock::now();
  const auto played = run_icosa({"play", bag.string(), "--delay", "0", "--rate", "20"}, {}, 60s);
  const double took_s = seconds_since(start);
  ASSERT_EQ(played.exit_code, 0) << describe(played);
  EXPECT_LT(took_s, 20.0) << describe(played);
  EXPECT_TRUE(contains(played.out, "12 samples published")) << played.out;
  EXPECT_TRUE(contains(played.out, "2 gaps longer than 10 s shortened")) << played.out;
  // One line per shortened gap, naming the bag, the topic and the time of the sample after it.
  std::size_t gap_lines = 0;
  for (const auto& line : lines_of(played.err)) {
    if (!contains(line, "shortened to 10 s")) continue;
    ++gap_lines;
    EXPECT_TRUE(contains(line, bag.string())) << line;
    EXPECT_TRUE(contains(line, "ground_truth")) << line;
  }
  EXPECT_EQ(gap_lines, 2u) << played.err;
  EXPECT_TRUE(contains(played.err, "(9223372036.854775807)")) << played.err;
  // The span in the header: 20.09 s of play time, of a bag that spans 7e9 s.
  EXPECT_TRUE(contains(played.err, "(20.1 s")) << played.err;

  const auto info = run_icosa({"bag", "info", bag.string(), "--json"});
  ASSERT_EQ(info.exit_code, 0) << describe(info);
  const auto json = nlohmann::json::parse(info.out);
  EXPECT_EQ(json["start_ns"].get<std::int64_t>(), 1'000'000'000'000'000'000);
  EXPECT_EQ(json["end_ns"].get<std::int64_t>(), kInt64Max);
  EXPECT_NEAR(json["duration_s"].get<double>(), 8.223372e9, 1e4);
  EXPECT_EQ(json["long_gaps"].get<int>(), 2);
  EXPECT_NEAR(json["play_duration_s"].get<double>(), 20.09, 0.001);
  const auto text = run_icosa({"bag", "info", bag.string()});
  ASSERT_EQ(text.exit_code, 0) << describe(text);
  EXPECT_TRUE(contains(text.out, "Gaps:              2 longer than 10 s")) << text.out;
}

TEST(PlayBadBags, NegativeAndOutOfOrderTimestampsDoNotBurst) {
  TemporaryDirectory dir;
  const auto bag = dir.path() / "negative.db3";
  const std::int64_t now = unix_ns();
  // 21 samples 0.5 s apart (10 s of bag time) stored in shuffled row order, and one at the
  // most negative int64. The old player measured from it: `timestamp - start` overflowed, went
  // negative, and every sample went out at once.
  std::vector<std::int64_t> times;
  for (int i = 0; i < 21; ++i) times.push_back(now + ((i * 8) % 21) * 500 * kMs);
  times.insert(times.begin() + 7, kInt64Min);
  write_state_bag(bag, times);

  // Time order: the negative sample, a gap shortened to 10 s, then the 10 s of samples. At
  // rate 10: 2 s.
  const auto start = Clock::now();
  const auto played = run_icosa({"play", bag.string(), "--delay", "0", "--rate", "10"}, {}, 60s);
  const double took_s = seconds_since(start);
  ASSERT_EQ(played.exit_code, 0) << describe(played);
  EXPECT_GE(took_s, 1.9) << "burst: " << describe(played);
  EXPECT_LT(took_s, 20.0) << describe(played);
  EXPECT_TRUE(contains(played.out, "22 samples published")) << played.out;
  EXPECT_TRUE(contains(played.out, "1 gap longer than 10 s shortened")) << played.out;
  EXPECT_TRUE(contains(played.err, "(-9223372036.854775808)")) << played.err;

  // --start-offset counts in the same (shortened) time: 15 s in is 5 s into the real samples,
  // so 11 of them remain (1 s at rate 10).
  const auto offset = run_icosa(
      {"play", bag.string(), "--delay", "0", "--rate", "10", "--start-offset", "15"}, {}, 60s);
  ASSERT_EQ(offset.exit_code, 0) << describe(offset);
  EXPECT_TRUE(contains(offset.out, "11 samples published")) << offset.out;
}

TEST(PlayBadBags, UndecodableSamplesAreCountedPerTopicAndWarnedOnce) {
  TemporaryDirectory dir;
  const auto bag = dir.path() / "corrupt.db3";
  const std::int64_t now = unix_ns();
  {
    components::recorder::BagWriter writer(bag);
    const auto states = writer.add_topic({0, "ground_truth", "icosa::msg::GroundTruth", "cdr", ""});
    const auto goals = writer.add_topic({0, "goal", "icosa::msg::Goal", "cdr", ""});
    const auto lidar = writer.add_topic({0, "lidar", "sensor_msgs::msg::PointCloud2", "cdr", ""});
    const auto paths = writer.add_topic({0, "path", "icosa::msg::Path", "json", ""});
    std::int64_t t = now;
    for (int i = 0; i < 4; ++i) writer.write(states, t += kMs, state_cdr(i));
    const auto good = state_cdr(9);
    const std::vector<std::uint8_t> truncated(good.begin(), good.begin() + 10);
    writer.write(states, t += kMs, truncated);
    writer.write(states, t += kMs, std::vector<std::uint8_t>{0, 1, 0});  // not even a header
    std::vector<std::uint8_t> bad_header = good;
    bad_header[0] = 0xff;  // no CDR encapsulation
    bad_header[1] = 0xff;
    writer.write(states, t += kMs, bad_header);
    const auto goal = goal_cdr();
    writer.write(goals, t += kMs, goal);
    writer.write(goals, t += kMs, std::vector<std::uint8_t>(goal.begin(), goal.end() - 1));
    for (int i = 0; i < 3; ++i) writer.write(lidar, t += kMs, good);
    for (int i = 0; i < 2; ++i) writer.write(paths, t += kMs, good);
    writer.close();
    // No bytes at all.
    run_sql(bag, "INSERT INTO messages (topic_id, timestamp, data) VALUES (" +
                     std::to_string(states) + ", " + std::to_string(t + kMs) + ", X'')");
  }
  const auto played = run_icosa({"play", bag.string(), "--delay", "0"}, {}, 60s);
  ASSERT_EQ(played.exit_code, 0) << describe(played);
  EXPECT_TRUE(contains(played.out, "5 samples published")) << played.out;
  EXPECT_TRUE(contains(played.out, "5 undecodable samples dropped (goal 1, ground_truth 4)"))
      << played.out;
  EXPECT_TRUE(contains(played.out, "5 samples of skipped topics (lidar 3, path 2)")) << played.out;
  // Warned once per topic, each line naming the bag and the topic.
  const auto lines = lines_of(played.err);
  const auto count_lines = [&](const std::string& part) {
    std::size_t n = 0;
    for (const auto& line : lines) {
      if (contains(line, part)) {
        ++n;
        EXPECT_TRUE(contains(line, bag.string())) << line;
      }
    }
    return n;
  };
  EXPECT_EQ(count_lines("ground_truth sample"), 1u) << played.err;
  EXPECT_EQ(count_lines("goal sample"), 1u) << played.err;
  EXPECT_EQ(count_lines("skipping lidar (sensor_msgs::msg::PointCloud2, 3 samples)"), 1u)
      << played.err;
  EXPECT_EQ(count_lines("skipping path (icosa::msg::Path, 2 samples)"), 1u) << played.err;
}

TEST(PlayBadBags, OddTopicIdsPlay) {
  // Any int64 is a valid SQLite rowid; the old player indexed a vector by it (a negative id
  // wrote out of bounds, a huge one asked for exabytes).
  for (const std::string id : {"-1", "4000000000000000000"}) {
    TemporaryDirectory dir;
    const auto bag = dir.path() / "ids.db3";
    const std::int64_t now = unix_ns();
    write_state_bag(bag, {now, now + kMs, now + 2 * kMs});
    run_sql(bag, "UPDATE topics SET id = " + id + "; UPDATE messages SET topic_id = " + id);
    const auto played = run_icosa({"play", bag.string(), "--delay", "0"}, {}, 60s);
    EXPECT_EQ(played.exit_code, 0) << id << ": " << describe(played);
    EXPECT_TRUE(contains(played.out, "3 samples published")) << id << ": " << played.out;
  }
}

struct Defect {
  std::string name;
  std::string sql;       // run on a good bag (after drop_not_null when `relaxed`)
  bool relaxed;          // the tables lose their NOT NULL constraints first
  std::string expected;  // in the one line both `bag info` and `play` print
  bool info_too = true;  // `bag info` refuses it too (false: only play does)
  std::vector<std::string> play_args = {};
};

TEST(PlayBadBags, BrokenBagsAreOneLineUsageErrorsNamingTheBag) {
  const std::vector<Defect> defects{
      {"no messages table", "DROP TABLE messages", false, "no such table: messages"},
      {"no topics table", "DROP TABLE topics", false, "no such table: topics"},
      {"no metadata table", "DROP TABLE metadata", false, "no such table: metadata"},
      {"a column missing", "ALTER TABLE messages DROP COLUMN data", false, "no such column: data"},
      {"orphan message", "UPDATE messages SET topic_id = 99 WHERE id = 2", false,
       "topic_id 99, which no topic has"},
      {"NULL timestamp", "UPDATE messages SET timestamp = NULL WHERE id = 2", true,
       "message 2: its timestamp is NULL"},
      {"text timestamp", "UPDATE messages SET timestamp = 'soon' WHERE id = 2", false,
       "message 2: its timestamp is text"},
      {"NULL data", "UPDATE messages SET data = NULL WHERE id = 3", true,
       "message 3: its data is NULL"},
      {"NULL topic id", "UPDATE messages SET topic_id = NULL WHERE id = 1", true,
       "message 1: its topic_id is NULL"},
      {"NULL topic name", "UPDATE topics SET name = NULL", true, "topic 1: its name is NULL"},
      {"NULL topic type", "UPDATE topics SET type = NULL", true, "topic 1: its type is NULL"},
      {"unknown type asked for",
       "UPDATE topics SET type = 'sensor_msgs::msg::Imu'",
       false,
       "topic 'ground_truth' has type sensor_msgs::msg::Imu, not icosa's icosa::msg::GroundTruth",
       false,
       {"--topics", "ground_truth"}},
      {"unknown format asked for",
       "UPDATE topics SET serialization_format = 'json'",
       false,
       "topic 'ground_truth' is serialized as 'json', not 'cdr'",
       false,
       {"--topics", "ground_truth"}},
      {"nothing playable", "UPDATE topics SET name = 'lidar', type = 'sensor_msgs::msg::Imu'",
       false, "nothing to play: lidar (sensor_msgs::msg::Imu): not an icosa topic", false},
  };
  for (const auto& defect : defects) {
    SCOPED_TRACE(defect.name);
    TemporaryDirectory dir;
    const auto bag = dir.path() / "broken.db3";
    const std::int64_t now = unix_ns();
    write_state_bag(bag, {now, now + kMs, now + 2 * kMs});
    if (defect.relaxed) drop_not_null(bag);
    run_sql(bag, defect.sql);
    std::vector<std::string> play{"play", bag.string(), "--delay", "0"};
    play.insert(play.end(), defect.play_args.begin(), defect.play_args.end());
    expect_user_error(run_icosa(play, {}, 60s), {bag.string(), defect.expected});
    const auto info = run_icosa({"bag", "info", bag.string()});
    if (defect.info_too) {
      expect_user_error(info, {bag.string(), defect.expected});
    } else {
      EXPECT_EQ(info.exit_code, 0) << describe(info);  // info shows what the bag holds
    }
  }
}

}  // namespace
}  // namespace icosa::cli_testing
