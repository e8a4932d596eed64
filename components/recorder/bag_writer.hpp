#pragma once

#include <filesystem>
#include <memory>
#include <span>

#include "components/recorder/bag_types.hpp"

namespace icosa::components::recorder {

class SqliteDatabase;
class SqliteStatement;

// Writes a bag. Writes go into an open transaction that commit() closes (the recorder commits a
// batch every fraction of a second); the file is in WAL mode, so a process killed between
// commits leaves a readable bag that lacks only the uncommitted batch. Not thread safe.
class BagWriter {
 public:
  // Creates `file`; throws std::runtime_error when it exists (unless overwrite) or cannot be
  // created.
  explicit BagWriter(const std::filesystem::path& file, bool overwrite = false);
  // Commits and closes (see close()).
  ~BagWriter();
  BagWriter(const BagWriter&) = delete;
  BagWriter& operator=(const BagWriter&) = delete;

  // Registers a topic and returns its id.
  std::int64_t add_topic(BagTopic topic);
  void write(std::int64_t topic_id, std::int64_t timestamp_ns, std::span<const std::uint8_t> data);
  // Ends the open transaction (durable from here on) and opens the next.
  void commit();
  // Commits, stores `metadata` (JSON text) and folds the WAL back into the one file.
  void close(const std::string& metadata = "{}");

  const std::filesystem::path& file() const;

 private:
  std::unique_ptr<SqliteDatabase> db_;
  std::unique_ptr<SqliteStatement> insert_message_;
  bool closed_ = false;
};

}  // namespace icosa::components::recorder
