#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "components/recorder/bag_types.hpp"

namespace icosa::components::recorder {

class SqliteDatabase;
class SqliteStatement;

// Per topic: its description and how many messages it has.
struct BagTopicSummary {
  BagTopic topic;
  std::uint64_t count = 0;
};

// What `icosa bag info` prints.
struct BagSummary {
  std::filesystem::path file;
  std::uint64_t size_bytes = 0;
  std::uint64_t messages = 0;
  std::int64_t start_ns = 0;  // first message (0 when empty)
  std::int64_t end_ns = 0;    // last message
  bool closed = false;        // the recorder stored its metadata (false after a kill)
  std::vector<BagTopicSummary> topics;
  // end - start, in unsigned arithmetic: any two int64 timestamps are at most 2^64 - 1 ns apart.
  double duration_s() const {
    return static_cast<double>(static_cast<std::uint64_t>(end_ns) -
                               static_cast<std::uint64_t>(start_ns)) *
           1e-9;
  }
};

// Reads a bag, also one a recorder is still writing or one whose recorder was killed (its WAL
// is read too). A bag is untrusted input: whatever is wrong with it (missing, no SQLite file, a
// table or column missing, a NULL or mistyped column, a message whose topic_id no topic has, a
// damaged page) is one BagError naming the file and the defect, from the constructor (the file
// and its tables; every topic row), summary() (every message row) or Cursor::next() (the row it
// reads, for a bag that grew since).
class BagReader {
 public:
  explicit BagReader(const std::filesystem::path& file);
  ~BagReader();
  BagReader(const BagReader&) = delete;
  BagReader& operator=(const BagReader&) = delete;

  const std::filesystem::path& file() const { return file_; }
  const std::vector<BagTopic>& topics() const { return topics_; }
  // nullptr when the bag has no topic of that name.
  const BagTopic* find_topic(std::string_view name) const;
  BagSummary summary();

  // Messages in timestamp order (ties in recording order) from `from_ns` on, of the given
  // topic ids (all when empty).
  class Cursor {
   public:
    ~Cursor();
    Cursor(Cursor&&) noexcept;
    // The next message, or nullopt at the end.
    std::optional<BagMessage> next();

   private:
    friend class BagReader;
    Cursor(const BagReader& reader, std::unique_ptr<SqliteStatement> statement, bool with_data);
    const BagReader* reader_;
    std::unique_ptr<SqliteStatement> statement_;
    bool with_data_;
  };
  Cursor messages(std::int64_t from_ns = 0, const std::vector<std::int64_t>& topic_ids = {});
  // Messages before `before_ns`, same order.
  Cursor messages_before(std::int64_t before_ns, const std::vector<std::int64_t>& topic_ids);
  // Every message without its data (left empty), same order: for scanning the timeline.
  Cursor timestamps();

 private:
  Cursor query(const std::string& condition, std::int64_t bound,
               const std::vector<std::int64_t>& topic_ids, bool with_data = true);
  bool has_topic(std::int64_t id) const;
  [[noreturn]] void fail_message_row() const;

  std::filesystem::path file_;
  std::unique_ptr<SqliteDatabase> db_;
  std::vector<BagTopic> topics_;
};

}  // namespace icosa::components::recorder
