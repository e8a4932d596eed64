#include "components/recorder/bag_reader.hpp"

#include <stdexcept>
#include <string>

#include "components/recorder/bag_error.hpp"
#include "components/recorder/sqlite_database.hpp"

namespace icosa::recorder {
namespace {

// Read-write when possible: opening a killed recorder's bag folds its WAL in.
SqliteDatabase::Mode open_mode(const std::filesystem::path& file) {
  std::error_code error;
  const auto perms = std::filesystem::status(file, error).permissions();
  const bool writable =
      (perms & std::filesystem::perms::owner_write) != std::filesystem::perms::none;
  return writable ? SqliteDatabase::Mode::create : SqliteDatabase::Mode::read_only;
}

}  // namespace

BagReader::BagReader(const std::filesystem::path& file) {
  if (!std::filesystem::is_regular_file(file)) {
    throw BagError(file.string() + ": no such bag file");
  }
  db_ = std::make_unique<SqliteDatabase>(file, open_mode(file));
  try {
    SqliteStatement version(*db_, "SELECT schema_version FROM schema");
    if (!version.step() || version.integer(0) != kBagSchemaVersion) {
      db_->fail("not an icosa bag of schema " + std::to_string(kBagSchemaVersion));
    }
  } catch (const std::runtime_error& error) {
    throw BagError(file.string() + ": not an icosa bag (" + error.what() + ")");
  }
  SqliteStatement rows(*db_,
                       "SELECT id, name, type, serialization_format, offered_qos_profiles "
                       "FROM topics ORDER BY id");
  while (rows.step()) {
    topics_.push_back(
        BagTopic{rows.integer(0), rows.text(1), rows.text(2), rows.text(3), rows.text(4)});
  }
}

BagReader::~BagReader() = default;

const BagTopic* BagReader::find_topic(std::string_view name) const {
  for (const auto& topic : topics_) {
    if (topic.name == name) return &topic;
  }
  return nullptr;
}

BagSummary BagReader::summary() {
  BagSummary summary;
  summary.file = db_->file();
  std::error_code error;
  summary.size_bytes = std::filesystem::file_size(db_->file(), error);
  SqliteStatement range(*db_, "SELECT COUNT(*), MIN(timestamp), MAX(timestamp) FROM messages");
  if (range.step()) {
    summary.messages = static_cast<std::uint64_t>(range.integer(0));
    summary.start_ns = range.integer(1);
    summary.end_ns = range.integer(2);
  }
  SqliteStatement counts(*db_, "SELECT topic_id, COUNT(*) FROM messages GROUP BY topic_id");
  std::vector<std::pair<std::int64_t, std::uint64_t>> per_topic;
  while (counts.step()) {
    per_topic.emplace_back(counts.integer(0), static_cast<std::uint64_t>(counts.integer(1)));
  }
  for (const auto& topic : topics_) {
    BagTopicSummary entry{topic, 0};
    for (const auto& [id, count] : per_topic) {
      if (id == topic.id) entry.count = count;
    }
    summary.topics.push_back(entry);
  }
  SqliteStatement metadata(*db_, "SELECT COUNT(*) FROM metadata");
  summary.closed = metadata.step() && metadata.integer(0) > 0;
  return summary;
}

BagReader::Cursor BagReader::query(const std::string& condition, std::int64_t bound,
                                   const std::vector<std::int64_t>& topic_ids) {
  std::string sql = "SELECT topic_id, timestamp, data FROM messages WHERE timestamp " + condition;
  if (!topic_ids.empty()) {
    sql += " AND topic_id IN (";
    for (std::size_t i = 0; i < topic_ids.size(); ++i) {
      sql += (i == 0 ? "" : ",") + std::to_string(topic_ids[i]);
    }
    sql += ")";
  }
  sql += " ORDER BY timestamp, id";
  auto statement = std::make_unique<SqliteStatement>(*db_, sql);
  statement->bind(1, bound);
  return Cursor(std::move(statement));
}

BagReader::Cursor BagReader::messages(std::int64_t from_ns,
                                      const std::vector<std::int64_t>& topic_ids) {
  return query(">= ?", from_ns, topic_ids);
}

BagReader::Cursor BagReader::messages_before(std::int64_t before_ns,
                                             const std::vector<std::int64_t>& topic_ids) {
  return query("< ?", before_ns, topic_ids);
}

BagReader::Cursor::Cursor(std::unique_ptr<SqliteStatement> statement)
    : statement_(std::move(statement)) {}
BagReader::Cursor::~Cursor() = default;
BagReader::Cursor::Cursor(Cursor&&) noexcept = default;

std::optional<BagMessage> BagReader::Cursor::next() {
  if (!statement_->step()) return std::nullopt;
  const auto blob = statement_->blob(2);
  return BagMessage{statement_->integer(0), statement_->integer(1),
                    std::vector<std::uint8_t>(blob.begin(), blob.end())};
}

}  // namespace icosa::recorder
