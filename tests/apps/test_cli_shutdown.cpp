// A container stopped by SIGTERM leaves no Fast DDS shared-memory files in
// /dev/shm. SERIAL in CTest: no other test may create or remove them meanwhile.
#include <gtest/gtest.h>
#include <signal.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <string>

#include "tests/apps/cli_test_support.hpp"

namespace icosa::cli_testing {
namespace {

using FileSet = std::set<std::string>;

const std::filesystem::path kShm = "/dev/shm";

FileSet shm_files() {
  FileSet names;
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(kShm, error)) {
    names.insert(entry.path().filename().string());
  }
  return names;
}

// Segments and data-sharing pools belong to one process and must go with it;
// fastrtps_port<N> files (and their _el and semaphores) are shared and reused.
bool is_per_process_file(const std::string& name) {
  static const std::regex pattern("(sem\\.)?fastrtps_[0-9a-f]+(_el|_mutex)?|fast_datasharing_.*");
  return std::regex_match(name, pattern);
}

bool is_port_file(const std::string& name) {
  static const std::regex pattern("fastrtps_port[0-9]+");
  return std::regex_match(name, pattern);
}

FileSet new_per_process_files(const FileSet& before, const FileSet& after) {
  FileSet added;
  for (const auto& name : after) {
    if (!before.count(name) && is_per_process_file(name)) added.insert(name);
  }
  return added;
}

std::size_t port_file_count(const FileSet& files) {
  std::size_t count = 0;
  for (const auto& name : files) count += is_port_file(name) ? 1 : 0;
  return count;
}

// The /dev/shm files a live process has mapped or open: these are surely its
// own, whatever other processes on the machine do to /dev/shm.
FileSet shm_files_used_by(int pid) {
  FileSet names;
  const std::string proc = "/proc/" + std::to_string(pid);
  std::ifstream maps(proc + "/maps");
  for (std::string line; std::getline(maps, line);) {
    const auto at = line.find("/dev/shm/");
    if (at != std::string::npos) names.insert(line.substr(at + 9));
  }
  std::error_code error;
  for (const auto& fd : std::filesystem::directory_iterator(proc + "/fd", error)) {
    const auto target = std::filesystem::read_symlink(fd.path(), error).string();
    if (target.rfind("/dev/shm/", 0) == 0) names.insert(target.substr(9));
  }
  FileSet own;
  for (const auto& name : names) {
    if (is_per_process_file(name)) own.insert(name);
  }
  return own;
}

// Runs the small demo, lets samples flow, SIGTERMs it; returns the
// per-process shm files it used while running.
FileSet run_and_terminate() {
  BackgroundContainer container(fixture("small_demo.yaml"));
  EXPECT_TRUE(container.wait_until_running()) << container.describe();
  // Samples flowing means every shared-memory segment is in use.
  const auto echo = run_icosa({"topic", "echo", "ground_truth", "--count", "1", "--timeout", "10"});
  EXPECT_EQ(echo.exit_code, 0) << describe(echo);
  const FileSet used = shm_files_used_by(container.pid());
  EXPECT_EQ(container.stop(SIGTERM), 0) << container.describe();
  EXPECT_TRUE(container.stdout_text().find("stopped cleanly") != std::string::npos)
      << container.describe();
  return used;
}

std::string join(const FileSet& names) {
  std::string text;
  for (const auto& name : names) text += " " + name;
  return text;
}

TEST(CliShutdown, SigtermLeavesNoSharedMemoryFiles) {
  const FileSet before = shm_files();

  const FileSet used_first = run_and_terminate();
  // Zero only if Fast DDS used no shared memory (then nothing could leak).
  ::testing::Test::RecordProperty("shm_files_used", static_cast<int>(used_first.size()));
  const FileSet after_first = shm_files();
  FileSet left;
  for (const auto& name : used_first) {
    if (std::filesystem::exists(kShm / name)) left.insert(name);
  }
  EXPECT_TRUE(left.empty()) << "the container's own files remain:" << join(left);
  EXPECT_TRUE(new_per_process_files(before, after_first).empty())
      << "new files after the first run:" << join(new_per_process_files(before, after_first));

  // A second run reuses the port files rather than adding more.
  run_and_terminate();
  const FileSet after_second = shm_files();
  EXPECT_TRUE(new_per_process_files(before, after_second).empty())
      << "new files after the second run:" << join(new_per_process_files(before, after_second));
  EXPECT_LE(port_file_count(after_second), port_file_count(after_first))
      << "port files grew:" << join(after_first) << " ->" << join(after_second);
}

}  // namespace
}  // namespace icosa::cli_testing
