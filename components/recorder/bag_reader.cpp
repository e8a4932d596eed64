#include "components/recorder/bag_reader.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>
#include <tuple>

#include "components/recorder/bag_error.hpp"
#include "components/recorder/sqlite_database.hpp"

namespace icosa::components::recorder {
namespace {

// Read-write when possible: opening a killed recorder's bag folds its WAL in.
SqliteDatabase::Mode open_mode(const std::filesystem::path& file) {
  std::error_code error;
  const auto perms = std::filesystem::status(file, error).permissions();
  const bool writable =
      (perms & std::filesystem::perms::owner_write) != std::filesystem::perms::none;
  return writable ? SqliteDatabase::Mode::create : SqliteDatabase::Mode::read_only;
}

using Type = SqliteStatement::Type;

const char* type_name(Type type) {
  switch (type) {
    case Type::integer:
      return "integer";
    case Type::real:
      return "real";
    case Type::text:
      return "text";
    case Type::blob:
      return "blob";
    case Type::null:
      break;
  }
  return "NULL";
}

// "its timestamp is NULL", "its data is text, not a blob"; "" when the column has the type.
std::string column_defect(const SqliteStatement& row, int column, const char* name, Type expected) {
  const Type type = row.type(column);
  if (type == expected) return "";
  std::string defect = std::string("its ") + name + " is " + type_name(type);
  if (type != Type::null) {
    defect += expected == Type::integer ? ", not an integer"
              : expected == Type::blob  ? ", not a blob"
                                        : ", not text";
  }
  return defect;
}

// The tables and columns the reader uses: a bag without one of them is no bag.
constexpr const char* kProbes[] = {
    "SELECT id, name, type, serialization_format, offered_qos_profiles FROM topics",
    "SELECT id, topic_id, timestamp, data FROM messages",
    "SELECT id, metadata_version, metadata FROM metadata",
};

}  // namespace

BagReader::BagReader(const std::filesystem::path& file) : file_(file) {
  if (!std::filesystem::is_regular_file(file)) {
    throw BagError(file.string() + ": no such bag file");
  }
  db_ = std::make_unique<SqliteDatabase>(file, open_mode(file), /*input=*/true);
  const auto not_a_bag = [&](const std::string& why) {
    throw BagError(file.string() + ": not an icosa bag: " + why);
  };
  if (const std::string why = db_->check("SELECT schema_version FROM schema"); !why.empty()) {
    not_a_bag(why);
  }
  SqliteStatement version(*db_, "SELECT schema_version FROM schema");
  if (!version.step() || version.type(0) != Type::integer ||
      version.integer(0) != kBagSchemaVersion) {
    not_a_bag("its schema is not version " + std::to_string(kBagSchemaVersion));
  }
  for (const char* probe : kProbes) {
    if (const std::string why = db_->check(probe); !why.empty()) not_a_bag(why);
  }
  SqliteStatement rows(*db_,
                       "SELECT id, name, type, serialization_format, offered_qos_profiles "
                       "FROM topics ORDER BY id");
  const char* const columns[] = {"name", "type", "serialization_format", "offered_qos_profiles"};
  while (rows.step()) {
    if (const auto defect = column_defect(rows, 0, "id", Type::integer); !defect.empty()) {
      throw BagError(file.string() + ": a topic row: " + defect);
    }
    const std::string where = file.string() + ": topic " + std::to_string(rows.integer(0)) + ": ";
    for (int column = 1; column <= 4; ++column) {
      const char* name = columns[column - 1];
      if (const auto defect = column_defect(rows, column, name, Type::text); !defect.empty()) {
        throw BagError(where + defect);
      }
      if (column <= 3 && rows.text(column).empty())
        throw BagError(where + "its " + name + " is empty");
    }
    BagTopic topic{rows.integer(0), rows.text(1), rows.text(2), rows.text(3), rows.text(4)};
    if (const BagTopic* twin = find_topic(topic.name)) {
      throw BagError(where + "its name '" + topic.name + "' is topic " + std::to_string(twin->id) +
                     "'s too");
    }
    topics_.push_back(std::move(topic));
  }
}

BagReader::~BagReader() = default;

const BagTopic* BagReader::find_topic(std::string_view name) const {
  for (const auto& topic : topics_) {
    if (topic.name == name) return &topic;
  }
  return nullptr;
}

bool BagReader::has_topic(std::int64_t id) const {
  return std::any_of(topics_.begin(), topics_.end(),
                     [&](const BagTopic& topic) { return topic.id == id; });
}

// Names the first message row with a column of the wrong type (summary() saw there is one).
void BagReader::fail_message_row() const {
  SqliteStatement row(*db_,
                      "SELECT id, topic_id, timestamp, data FROM messages WHERE "
                      "typeof(topic_id) != 'integer' OR typeof(timestamp) != 'integer' OR "
                      "typeof(data) != 'blob' ORDER BY id LIMIT 1");
  if (row.step()) {
    const std::string where = file_.string() + ": message " + std::to_string(row.integer(0)) + ": ";
    for (const auto& [column, name, type] :
         {std::tuple{1, "topic_id", Type::integer}, std::tuple{2, "timestamp", Type::integer},
          std::tuple{3, "data", Type::blob}}) {
      if (const auto defect = column_defect(row, column, name, type); !defect.empty()) {
        throw BagError(where + defect);
      }
    }
  }
  throw BagError(file_.string() + ": a message row changed while it was read");
}

BagSummary BagReader::summary() {
  BagSummary summary;
  summary.file = db_->file();
  std::error_code error;
  summary.size_bytes = std::filesystem::file_size(db_->file(), error);
  // One pass over the rows: the count per topic, and whether any row is malformed.
  SqliteStatement counts(*db_,
                         "SELECT topic_id, typeof(topic_id), COUNT(*), MIN(id), "
                         "SUM(typeof(timestamp) != 'integer' OR typeof(data) != 'blob') "
                         "FROM messages GROUP BY topic_id");
  std::vector<std::pair<std::int64_t, std::uint64_t>> per_topic;
  while (counts.step()) {
    if (counts.text(1) != "integer" || counts.integer(4) != 0) fail_message_row();
    const std::int64_t id = counts.integer(0);
    const auto count = static_cast<std::uint64_t>(counts.integer(2));
    if (!has_topic(id)) {
      throw BagError(file_.string() + ": message " + std::to_string(counts.integer(3)) +
                     " has topic_id " + std::to_string(id) + ", which no topic has (" +
                     std::to_string(count) + (count == 1 ? " such message)" : " such messages)"));
    }
    per_topic.emplace_back(id, count);
  }
  SqliteStatement range(*db_, "SELECT COUNT(*), MIN(timestamp), MAX(timestamp) FROM messages");
  if (range.step()) {
    summary.messages = static_cast<std::uint64_t>(range.integer(0));
    summary.start_ns = range.integer(1);
    summary.end_ns = range.integer(2);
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
                                   const std::vector<std::int64_t>& topic_ids, bool with_data) {
  std::string sql = std::string("SELECT id, topic_id, timestamp") + (with_data ? ", data" : "") +
                    " FROM messages WHERE timestamp " + condition;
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
  return Cursor(*this, std::move(statement), with_data);
}

BagReader::Cursor BagReader::messages(std::int64_t from_ns,
                                      const std::vector<std::int64_t>& topic_ids) {
  return query(">= ?", from_ns, topic_ids);
}

BagReader::Cursor BagReader::messages_before(std::int64_t before_ns,
                                             const std::vector<std::int64_t>& topic_ids) {
  return query("< ?", before_ns, topic_ids);
}

BagReader::Cursor BagReader::timestamps() {
  return query(">= ?", std::numeric_limits<std::int64_t>::min(), {}, /*with_data=*/false);
}

BagReader::Cursor::Cursor(const BagReader& reader, std::unique_ptr<SqliteStatement> statement,
                          bool with_data)
    : reader_(&reader), statement_(std::move(statement)), with_data_(with_data) {}
BagReader::Cursor::~Cursor() = default;
BagReader::Cursor::Cursor(Cursor&&) noexcept = default;

std::optional<BagMessage> BagReader::Cursor::next() {
  if (!statement_->step()) return std::nullopt;
  const SqliteStatement& row = *statement_;
  // The row is checked again: a bag still being written may have gained it after summary().
  const auto fail = [&](const std::string& what) {
    throw BagError(reader_->file_.string() + ": message " + std::to_string(row.integer(0)) + what);
  };
  std::string defect = column_defect(row, 1, "topic_id", Type::integer);
  if (defect.empty()) defect = column_defect(row, 2, "timestamp", Type::integer);
  if (defect.empty() && with_data_) defect = column_defect(row, 3, "data", Type::blob);
  if (!defect.empty()) fail(": " + defect);
  const std::int64_t topic_id = row.integer(1);
  if (!reader_->has_topic(topic_id)) {
    fail(" has topic_id " + std::to_string(topic_id) + ", which no topic has");
  }
  BagMessage message{topic_id, row.integer(2), {}};
  if (with_data_) {
    const auto blob = row.blob(3);
    message.data.assign(blob.begin(), blob.end());
  }
  return message;
}

}  // namespace icosa::components::recorder
