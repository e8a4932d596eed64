#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

#include "components/recorder/bag_types.hpp"

namespace icosa::recorder {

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
  double duration_s() const { return static_cast<double>(end_ns - start_ns) * 1e-9; }
};

// Reads a bag, also one a recorder is still writing or one whose recorder was killed (its WAL
// is read too). Throws std::runtime_error naming the file when it is missing or no bag.
class BagReader {
 public:
  explicit BagReader(const std::filesystem::path& file);
  ~BagReader();
  BagReader(const BagReader&) = delete;
  BagReader& operator=(const BagReader&) = delete;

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
    explicit Cursor(std::unique_ptr<SqliteStatement> statement);
    std::unique_ptr<SqliteStatement> statement_;
  };
  Cursor messages(std::int64_t from_ns = 0, const std::vector<std::int64_t>& topic_ids = {});
  // Messages before `before_ns`, same order.
  Cursor messages_before(std::int64_t before_ns, const std::vector<std::int64_t>& topic_ids);

 private:
  Cursor query(const std::string& condition, std::int64_t bound,
               const std::vector<std::int64_t>& topic_ids);

  std::unique_ptr<SqliteDatabase> db_;
  std::vector<BagTopic> topics_;
};

}  // namespace icosa::recorder
