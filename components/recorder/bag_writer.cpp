#include "components/recorder/bag_writer.hpp"

#include <stdexcept>

#include "components/recorder/bag_error.hpp"
#include "components/recorder/sqlite_database.hpp"

namespace icosa::components::recorder {

BagWriter::BagWriter(const std::filesystem::path& file, bool overwrite) {
  if (std::filesystem::exists(file)) {
    if (!overwrite) {
      throw BagError(file.string() + ": exists (choose another -o, or --overwrite)");
    }
    std::filesystem::remove(file);
    std::filesystem::remove(file.string() + "-wal");
    std::filesystem::remove(file.string() + "-shm");
  }
  if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path());
  db_ = std::make_unique<SqliteDatabase>(file, SqliteDatabase::Mode::create);
  db_->execute("PRAGMA journal_mode=WAL");
  // NORMAL: a commit survives a killed process (not a power cut) without an fsync per batch.
  db_->execute("PRAGMA synchronous=NORMAL");
  db_->execute(
      "CREATE TABLE schema(schema_version INTEGER PRIMARY KEY, ros_distro TEXT NOT NULL);"
      "CREATE TABLE metadata(id INTEGER PRIMARY KEY, metadata_version INTEGER NOT NULL, "
      "metadata TEXT NOT NULL);"
      "CREATE TABLE topics(id INTEGER PRIMARY KEY, name TEXT NOT NULL, type TEXT NOT NULL, "
      "serialization_format TEXT NOT NULL, offered_qos_profiles TEXT NOT NULL);"
      "CREATE TABLE messages(id INTEGER PRIMARY KEY, topic_id INTEGER NOT NULL, "
      "timestamp INTEGER NOT NULL, data BLOB NOT NULL);"
      "CREATE INDEX timestamp_idx ON messages (timestamp ASC);");
  SqliteStatement(*db_, "INSERT INTO schema VALUES (?, 'icosa')")
      .bind(1, std::int64_t{kBagSchemaVersion})
      .run();
  insert_message_ = std::make_unique<SqliteStatement>(
      *db_, "INSERT INTO messages (topic_id, timestamp, data) VALUES (?, ?, ?)");
  db_->execute("BEGIN");
}

BagWriter::~BagWriter() {
  try {
    close();
  } catch (...) {  // a destructor must not throw; the committed batches are on disk
  }
}

std::int64_t BagWriter::add_topic(BagTopic topic) {
  SqliteStatement insert(*db_,
                         "INSERT INTO topics (name, type, serialization_format, "
                         "offered_qos_profiles) VALUES (?, ?, ?, ?)");
  insert.bind(1, topic.name)
      .bind(2, topic.type)
      .bind(3, topic.serialization_format)
      .bind(4, topic.offered_qos)
      .run();
  return db_->last_insert_rowid();
}

void BagWriter::write(std::int64_t topic_id, std::int64_t timestamp_ns,
                      std::span<const std::uint8_t> data) {
  insert_message_->bind(1, topic_id).bind(2, timestamp_ns).bind(3, data).run();
}

void BagWriter::commit() {
  db_->execute("COMMIT");
  db_->execute("BEGIN");
}

void BagWriter::close(const std::string& metadata) {
  if (closed_) return;
  closed_ = true;
  db_->execute("COMMIT");
  SqliteStatement(*db_, "INSERT INTO metadata (metadata_version, metadata) VALUES (1, ?)")
      .bind(1, metadata)
      .run();
  insert_message_.reset();
  // One self-contained file once closed (no -wal / -shm beside it).
  db_->execute("PRAGMA journal_mode=DELETE");
}

const std::filesystem::path& BagWriter::file() const { return db_->file(); }

}  // namespace icosa::components::recorder
