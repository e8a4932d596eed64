#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>

struct sqlite3;
struct sqlite3_stmt;

namespace icosa::components::recorder {

// A thin owner of one SQLite connection: errors become std::runtime_error naming the file and
// SQLite's message, so the bag classes read as SQL.
class SqliteDatabase {
 public:
  enum class Mode { create, read_only };
  // `input`: the file is a user's input (a bag to read), so its errors (not a database, a
  // damaged page) are BagError, which the CLI reports as a usage error.
  SqliteDatabase(const std::filesystem::path& file, Mode mode, bool input = false);
  ~SqliteDatabase();
  SqliteDatabase(const SqliteDatabase&) = delete;
  SqliteDatabase& operator=(const SqliteDatabase&) = delete;

  void execute(const std::string& sql);
  // Why `sql` cannot be prepared ("no such table: messages"), or "" when it can.
  std::string check(const std::string& sql);
  std::int64_t last_insert_rowid();
  sqlite3* handle() { return db_; }
  const std::filesystem::path& file() const { return file_; }
  [[noreturn]] void fail(const std::string& what) const;

 private:
  std::filesystem::path file_;
  sqlite3* db_ = nullptr;
  bool input_ = false;
};

// One prepared statement; bind from 1, columns from 0.
class SqliteStatement {
 public:
  SqliteStatement(SqliteDatabase& db, const std::string& sql);
  ~SqliteStatement();
  SqliteStatement(const SqliteStatement&) = delete;
  SqliteStatement& operator=(const SqliteStatement&) = delete;

  SqliteStatement& bind(int index, std::int64_t value);
  SqliteStatement& bind(int index, const std::string& value);
  SqliteStatement& bind(int index, std::span<const std::uint8_t> blob);
  // true while a row is available; false when done.
  bool step();
  // Runs a statement that returns no row, then resets it for the next bind.
  void run();
  void reset();

  // A column's storage class in this row (SQLite columns hold any type, whatever the schema).
  enum class Type { integer, real, text, blob, null };
  Type type(int column) const;
  std::int64_t integer(int column) const;
  std::string text(int column) const;
  std::span<const std::uint8_t> blob(int column) const;
  bool is_null(int column) const;

 private:
  SqliteDatabase& db_;
  sqlite3_stmt* statement_ = nullptr;
};

}  // namespace icosa::components::recorder
