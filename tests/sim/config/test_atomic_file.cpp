// Results written atomically: the old file stays whole until the new one is complete, a
// private key is never readable by others, no temporary file is left behind, and writers
// of one path at the same time do not trip over each other's temporary file.
#include "sim/config/atomic_file.hpp"

#include <gtest/gtest.h>
#include <stdlib.h>
#include <sys/stat.h>

#include <fstream>
#include <sstream>
#include <thread>
#include <vector>

namespace icosa::sim::config {
namespace {

namespace fs = std::filesystem;

std::string read_text(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

class AtomicFile : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = "/tmp/icosa_atomic_XXXXXX";
    ASSERT_NE(mkdtemp(pattern.data()), nullptr);
    dir_ = pattern;
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::size_t entries() const {
    return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir_), {}));
  }
  fs::path dir_;
};

TEST_F(AtomicFile, ReplacesTheOldFileAndLeavesNoTemporary) {
  const auto file = dir_ / "sub" / "summary.json";
  write_file_atomically(file, "old\n");
  write_file_atomically(file, "new\n");
  EXPECT_EQ(read_text(file), "new\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(file.parent_path()), {}), 1);
}

TEST_F(AtomicFile, AKeyIsForItsOwnerOnlyFromTheStart) {
  const mode_t old_umask = ::umask(0);  // even with no umask to narrow it
  write_file_atomically(dir_ / "k.key", "secret", 0600);
  ::umask(old_umask);
  const auto perms = fs::status(dir_ / "k.key").permissions();
  EXPECT_EQ(perms & (fs::perms::group_all | fs::perms::others_all), fs::perms::none);
}

TEST_F(AtomicFile, AFailedWriteKeepsTheOldFile) {
  const auto file = dir_ / "summary.json";
  write_file_atomically(file, "the last good run\n");
  fs::create_directory(dir_ / "blocker");  // a folder cannot be replaced by a file
  EXPECT_THROW(write_file_atomically(dir_ / "blocker", "x"), std::runtime_error);
  EXPECT_THROW(write_file_atomically(file / "below_a_file", "x"), std::exception);
  EXPECT_EQ(read_text(file), "the last good run\n");
  EXPECT_EQ(entries(), 2u) << "a temporary file was left behind";
}

TEST_F(AtomicFile, WritersOfOnePathAtOnceEachWriteAWholeFile) {
  const auto file = dir_ / "shared.txt";
  std::vector<std::thread> writers;
  std::atomic<int> failures{0};
  for (int w = 0; w < 8; ++w) {
    writers.emplace_back([&, w] {
      const std::string content(10000, static_cast<char>('a' + w));
      for (int i = 0; i < 20; ++i) {
        try {
          write_file_atomically(file, content);
        } catch (const std::exception&) {
          ++failures;
        }
      }
    });
  }
  for (auto& writer : writers) writer.join();
  EXPECT_EQ(failures, 0) << "writers collided on one temporary file";
  const std::string text = read_text(file);
  ASSERT_EQ(text.size(), 10000u);
  EXPECT_EQ(text, std::string(10000, text.front()));
  EXPECT_EQ(entries(), 1u);
}

}  // namespace
}  // namespace icosa::sim::config
