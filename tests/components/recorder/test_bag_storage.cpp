// Bags without DDS: the rosbag2 sqlite3 layout, ordering, summaries, errors, and a writer
// killed between commits.
#include <gtest/gtest.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "components/recorder/bag_error.hpp"
#include "components/recorder/bag_reader.hpp"
#include "components/recorder/bag_writer.hpp"

namespace icosa::recorder {
namespace {

class BagStorage : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("icosa_bag_storage_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
};

std::vector<std::uint8_t> bytes(std::initializer_list<int> values) {
  std::vector<std::uint8_t> out;
  for (int v : values) out.push_back(static_cast<std::uint8_t>(v));
  return out;
}

TEST_F(BagStorage, UsesRosbag2sSqliteLayout) {
  const auto file = dir_ / "a.db3";
  {
    BagWriter writer(file);
    const auto id =
        writer.add_topic({0, "robot_state", "icosa::msg::RobotState", "cdr", "- preset: x\n"});
    writer.write(id, 5, bytes({1, 2, 3}));
    writer.close("{\"k\": 1}");
  }
  EXPECT_FALSE(std::filesystem::exists(file.string() + "-wal"));  // one file once closed
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open_v2(file.c_str(), &db, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
  const auto count = [&](const std::string& sql) {
    sqlite3_stmt* statement = nullptr;
    EXPECT_EQ(sqlite3_prepare_v2(db, sql.c_str(), -1, &statement, nullptr), SQLITE_OK) << sql;
    std::int64_t value = -1;
    if (statement != nullptr && sqlite3_step(statement) == SQLITE_ROW)
      value = sqlite3_column_int64(statement, 0);
    sqlite3_finalize(statement);
    return value;
  };
  // The columns rosbag2 reads, by name.
  EXPECT_EQ(count("SELECT COUNT(*) FROM topics WHERE name = 'robot_state' AND type = "
                  "'icosa::msg::RobotState' AND serialization_format = 'cdr' AND "
                  "offered_qos_profiles LIKE '- preset%'"),
            1);
  EXPECT_EQ(count("SELECT COUNT(*) FROM messages WHERE topic_id = 1 AND timestamp = 5 AND "
                  "length(data) = 3"),
            1);
  EXPECT_EQ(count("SELECT COUNT(*) FROM metadata WHERE metadata_version = 1"), 1);
  EXPECT_EQ(count("SELECT schema_version FROM schema"), 3);
  EXPECT_EQ(
      count("SELECT COUNT(*) FROM sqlite_master WHERE type = 'index' AND name = 'timestamp_idx'"),
      1);
  sqlite3_close(db);
}

TEST_F(BagStorage, ReadsMessagesInTimeOrderWithCountsPerTopic) {
  const auto file = dir_ / "b.db3";
  {
    BagWriter writer(file);
    const auto a = writer.add_topic({0, "clock", "icosa::msg::Clock", "cdr", ""});
    const auto b = writer.add_topic({0, "goal", "icosa::msg::Goal", "cdr", ""});
    writer.write(a, 300, bytes({3}));
    writer.write(b, 100, bytes({1}));
    writer.commit();
    writer.write(a, 200, bytes({2}));
    writer.write(a, 300, bytes({4}));  // a tie keeps the recording order
  }
  BagReader reader(file);
  const BagSummary summary = reader.summary();
  EXPECT_EQ(summary.messages, 4u);
  EXPECT_EQ(summary.start_ns, 100);
  EXPECT_EQ(summary.end_ns, 300);
  EXPECT_TRUE(summary.closed);
  ASSERT_EQ(summary.topics.size(), 2u);
  EXPECT_EQ(summary.topics[0].topic.name, "clock");
  EXPECT_EQ(summary.topics[0].count, 3u);
  EXPECT_EQ(summary.topics[1].count, 1u);

  std::vector<int> order;
  auto cursor = reader.messages();
  while (auto message = cursor.next()) order.push_back(message->data.at(0));
  EXPECT_EQ(order, (std::vector<int>{1, 2, 3, 4}));

  std::vector<int> clock_after_150;
  auto some = reader.messages(150, {reader.find_topic("clock")->id});
  while (auto message = some.next()) clock_after_150.push_back(message->data.at(0));
  EXPECT_EQ(clock_after_150, (std::vector<int>{2, 3, 4}));
  auto before = reader.messages_before(250, {});
  int earlier = 0;
  while (before.next()) ++earlier;
  EXPECT_EQ(earlier, 2);
}

TEST_F(BagStorage, UserMistakesAreBagErrorsNamingTheFile) {
  const auto missing = dir_ / "missing.db3";
  try {
    BagReader reader(missing);
    FAIL() << "no error";
  } catch (const BagError& error) {
    EXPECT_NE(std::string(error.what()).find("missing.db3: no such bag file"), std::string::npos);
  }
  const auto text = dir_ / "text.db3";
  std::ofstream(text) << "not sqlite at all, but long enough to look like a header............";
  EXPECT_THROW(BagReader reader(text), BagError);
  const auto existing = dir_ / "existing.db3";
  { BagWriter writer(existing); }
  EXPECT_THROW(BagWriter writer(existing), BagError);
  EXPECT_NO_THROW(BagWriter writer(existing, /*overwrite=*/true));
}

TEST_F(BagStorage, AKilledWriterLeavesEveryCommittedBatch) {
  const auto file = dir_ / "killed.db3";
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    BagWriter writer(file);
    const auto id = writer.add_topic({0, "clock", "icosa::msg::Clock", "cdr", ""});
    for (int i = 0; i < 1000; ++i) writer.write(id, i, bytes({i % 256}));
    writer.commit();
    for (int i = 1000; i < 1500; ++i) writer.write(id, i, bytes({i % 256}));  // never committed
    ::kill(::getpid(), SIGKILL);
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));
  BagReader reader(file);
  const BagSummary summary = reader.summary();
  EXPECT_EQ(summary.messages, 1000u);
  EXPECT_EQ(summary.end_ns, 999);
  EXPECT_FALSE(summary.closed);
}

}  // namespace
}  // namespace icosa::recorder
