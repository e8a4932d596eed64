// Fast DDS's own log (components/runtime/fastdds_log_capture.hpp): one line per entry on
// stderr, never on stdout, where it would mix with what a command prints (`icosa node list
// --json`); an error while a capture lives is the capture's alone.
#include <gtest/gtest.h>

#include <fastdds/dds/log/Log.hpp>
#include <iostream>
#include <optional>
#include <string>

#include "components/runtime/fastdds_log_capture.hpp"

namespace icosa::components::runtime {
namespace {

namespace dds = eprosima::fastdds::dds;

struct Printed {
  std::string out, err;
};

// What Fast DDS prints of `kind` `text` (logged under the category ICOSA_TEST).
Printed printed_by_fastdds(dds::Log::Kind kind, const std::string& text) {
  ::testing::internal::CaptureStdout();
  ::testing::internal::CaptureStderr();
  dds::Log::QueueLog(text + "\n  (./src/cpp/some/File.cpp:12)",
                     dds::Log::Context{__FILE__, __LINE__, __func__, "ICOSA_TEST"}, kind);
  dds::Log::Flush();
  std::cout.flush();
  std::cerr.flush();
  Printed printed;
  printed.out = ::testing::internal::GetCapturedStdout();
  printed.err = ::testing::internal::GetCapturedStderr();
  return printed;
}

TEST(FastddsLog, WarningsAndErrorsAreOneLineOnStderrAndNeverOnStdout) {
  route_fastdds_log_to_stderr();
  route_fastdds_log_to_stderr();  // a second call changes nothing
  const Printed error = printed_by_fastdds(dds::Log::Kind::Error, "an error of the test");
  EXPECT_EQ(error.out, "");
  EXPECT_EQ(error.err, "fastdds: ICOSA_TEST error: an error of the test\n");
  const Printed warning = printed_by_fastdds(dds::Log::Kind::Warning, "a warning of the test");
  EXPECT_EQ(warning.out, "");
  EXPECT_EQ(warning.err, "fastdds: ICOSA_TEST warning: a warning of the test\n");
}

TEST(FastddsLog, AnErrorWhileACaptureLivesIsTheCapturesAlone) {
  std::optional<FastddsLogCapture> capture(std::in_place);
  const Printed error = printed_by_fastdds(dds::Log::Kind::Error, "a refusal");
  EXPECT_EQ(error.out + error.err, "");
  EXPECT_EQ(capture->last_error("ICOSA_TEST"), "a refusal");
  const Printed warning = printed_by_fastdds(dds::Log::Kind::Warning, "a warning meanwhile");
  EXPECT_EQ(warning.err, "fastdds: ICOSA_TEST warning: a warning meanwhile\n");
  capture.reset();
  EXPECT_EQ(printed_by_fastdds(dds::Log::Kind::Error, "after").err,
            "fastdds: ICOSA_TEST error: after\n");
}

}  // namespace
}  // namespace icosa::components::runtime
