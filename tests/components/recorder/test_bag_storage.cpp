// Bags without DDS: the rosbag2 sqlite3 layout, ordering, summaries, errors, and a writer
// killed between commits.
#include <gtest/gtest.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "components/recorder/bag_error.hpp"
#include "components/recorder/bag_reader.hpp"
#include "components/recorder/bag_writer.hpp"

namespace icosa::components::recorder {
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
        writer.add_topic({0, "ground_truth", "icosa::msg::GroundTruth", "cdr", "- preset: x\n"});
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
  EXPECT_EQ(count("SELECT COUNT(*) FROM topics WHERE name = 'ground_truth' AND type = "
                  "'icosa::msg::GroundTruth' AND serialization_format = 'cdr' AND "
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

// Runs SQL on a bag file.
void run_sql(const std::filesystem::path& file, const std::string& statements) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(file.c_str(), &db), SQLITE_OK);
  char* error = nullptr;
  EXPECT_EQ(sqlite3_exec(db, statements.c_str(), nullptr, nullptr, &error), SQLITE_OK)
      << (error != nullptr ? error : "") << " in: " << statements;
  sqlite3_free(error);
  sqlite3_close(db);
}

// What reading the whole bag throws: "BagError: ..." (a user's bad input, exit status 2), "other:
// ..." (anything else), or "" when it reads.
std::string read_error(const std::filesystem::path& file) {
  try {
    BagReader reader(file);
    reader.summary();
    auto cursor = reader.messages(std::numeric_limits<std::int64_t>::min());
    while (cursor.next()) {
    }
    return "";
  } catch (const BagError& error) {
    return std::string("BagError: ") + error.what();
  } catch (const std::exception& error) {
    return std::string("other: ") + error.what();
  }
}

TEST_F(BagStorage, AnEmptySampleIsStoredAsAnEmptyBlob) {
  // Binding an empty span's null pointer bound NULL, which the NOT NULL column refused.
  const auto file = dir_ / "empty.db3";
  {
    BagWriter writer(file);
    const auto id = writer.add_topic({0, "clock", "icosa::msg::Clock", "cdr", ""});
    writer.write(id, 5, std::vector<std::uint8_t>{});
  }
  BagReader reader(file);
  auto cursor = reader.messages();
  const auto message = cursor.next();
  ASSERT_TRUE(message);
  EXPECT_TRUE(message->data.empty());
}

TEST_F(BagStorage, TheSpanOfExtremeTimestampsDoesNotOverflow) {
  const auto file = dir_ / "extreme.db3";
  {
    BagWriter writer(file);
    const auto id = writer.add_topic({0, "clock", "icosa::msg::Clock", "cdr", ""});
    writer.write(id, std::numeric_limits<std::int64_t>::max(), bytes({1}));
    writer.write(id, std::numeric_limits<std::int64_t>::min(), bytes({2}));
  }
  BagReader reader(file);
  const BagSummary summary = reader.summary();
  EXPECT_EQ(summary.start_ns, std::numeric_limits<std::int64_t>::min());
  EXPECT_EQ(summary.end_ns, std::numeric_limits<std::int64_t>::max());
  // 2^64 - 1 ns; `end - start` in int64 overflowed (to -1 ns).
  EXPECT_NEAR(summary.duration_s(), 18446744073.709551615, 1.0);
}

TEST_F(BagStorage, BrokenBagsAreBagErrorsNamingTheBagAndTheDefect) {
  struct Defect {
    const char* sql;
    bool relaxed;  // the tables lose their NOT NULL constraints first
    const char* expected;
  };
  const std::vector<Defect> defects{
      {"DROP TABLE messages", false, "not an icosa bag: no such table: messages"},
      {"DROP TABLE topics", false, "not an icosa bag: no such table: topics"},
      {"DROP TABLE metadata", false, "not an icosa bag: no such table: metadata"},
      {"ALTER TABLE topics DROP COLUMN serialization_format", false,
       "not an icosa bag: no such column: serialization_format"},
      {"UPDATE messages SET topic_id = 7 WHERE id = 2", false,
       "message 2 has topic_id 7, which no topic has (1 such message)"},
      {"UPDATE messages SET topic_id = NULL WHERE id = 1", true, "message 1: its topic_id is NULL"},
      {"UPDATE messages SET timestamp = NULL WHERE id = 2", true,
       "message 2: its timestamp is NULL"},
      {"UPDATE messages SET timestamp = 1.5 WHERE id = 2", false,
       "message 2: its timestamp is real, not an integer"},
      {"UPDATE messages SET data = NULL WHERE id = 3", true, "message 3: its data is NULL"},
      {"UPDATE messages SET data = 12 WHERE id = 3", false,
       "message 3: its data is integer, not a blob"},
      {"UPDATE topics SET name = NULL", true, "topic 1: its name is NULL"},
      {"UPDATE topics SET serialization_format = NULL", true,
       "topic 1: its serialization_format is NULL"},
      {"UPDATE topics SET offered_qos_profiles = NULL", true,
       "topic 1: its offered_qos_profiles is NULL"},
      {"UPDATE topics SET name = ''", false, "topic 1: its name is empty"},
      {"INSERT INTO topics (name, type, serialization_format, offered_qos_profiles) VALUES "
       "('clock', 'icosa::msg::Clock', 'cdr', '')",
       false, "topic 2: its name 'clock' is topic 1's too"},
  };
  for (const auto& defect : defects) {
    SCOPED_TRACE(defect.sql);
    const auto file = dir_ / "broken.db3";
    std::filesystem::remove(file);
    {
      BagWriter writer(file);
      const auto id = writer.add_topic({0, "clock", "icosa::msg::Clock", "cdr", ""});
      for (int i = 0; i < 3; ++i) writer.write(id, 100 + i, bytes({i}));
    }
    ASSERT_EQ(read_error(file), "");
    if (defect.relaxed) {
      run_sql(file,
              "CREATE TABLE m2(id INTEGER PRIMARY KEY, topic_id INTEGER, timestamp INTEGER, "
              "data BLOB); INSERT INTO m2 SELECT * FROM messages; DROP TABLE messages; "
              "ALTER TABLE m2 RENAME TO messages;"
              "CREATE TABLE t2(id INTEGER PRIMARY KEY, name TEXT, type TEXT, "
              "serialization_format TEXT, offered_qos_profiles TEXT); INSERT INTO t2 SELECT * "
              "FROM topics; DROP TABLE topics; ALTER TABLE t2 RENAME TO topics;");
    }
    run_sql(file, defect.sql);
    const std::string error = read_error(file);
    EXPECT_EQ(error.rfind("BagError: " + file.string() + ": ", 0), 0u) << error;
    EXPECT_NE(error.find(defect.expected), std::string::npos) << error;
    EXPECT_EQ(error.find('\n'), std::string::npos) << error;  // one line
  }
}

TEST_F(BagStorage, ADamagedPageIsABagError) {
  const auto file = dir_ / "damaged.db3";
  {
    BagWriter writer(file);
    const auto id = writer.add_topic({0, "clock", "icosa::msg::Clock", "cdr", ""});
    for (int i = 0; i < 2000; ++i) writer.write(id, i, std::vector<std::uint8_t>(100, 7));
  }
  ASSERT_GT(std::filesystem::file_size(file), 40u * 4096u);
  {
    std::fstream bytes(file, std::ios::in | std::ios::out | std::ios::binary);
    bytes.seekp(20 * 4096);
    const std::string garbage(4096, '\xff');
    bytes.write(garbage.data(), static_cast<std::streamsize>(garbage.size()));
  }
  const std::string error = read_error(file);
  EXPECT_EQ(error.rfind("BagError: " + file.string() + ": ", 0), 0u) << error;
}

TEST_F(BagStorage, ACursorRefusesARowThatGoesBadWhileItReads) {
  // A bag still being written can gain rows after summary() looked: the cursor checks each row.
  const auto file = dir_ / "growing.db3";
  {
    BagWriter writer(file);
    const auto id = writer.add_topic({0, "clock", "icosa::msg::Clock", "cdr", ""});
    for (int i = 0; i < 3; ++i) writer.write(id, 100 + i, bytes({i}));
  }
  BagReader reader(file);
  reader.summary();
  run_sql(file, "INSERT INTO messages (topic_id, timestamp, data) VALUES (5, 200, X'00')");
  auto cursor = reader.messages();
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(cursor.next());
  try {
    cursor.next();
    FAIL() << "no error";
  } catch (const BagError& error) {
    EXPECT_NE(std::string(error.what()).find("message 4 has topic_id 5, which no topic has"),
              std::string::npos)
        << error.what();
  }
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
}  // namespace icosa::components::recorder
