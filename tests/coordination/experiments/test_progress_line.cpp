// The progress line: jobs done, per-variant fraction, elapsed and ETA; width limit; the
// terminal and log-file printing modes.
#include "coordination/experiments/progress_line.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

namespace icosa::coordination::experiments {
namespace {

std::string read_all(std::FILE* file) {
  std::rewind(file);
  std::string text;
  for (int c; (c = std::fgetc(file)) != EOF;) text += static_cast<char>(c);
  return text;
}

TEST(FormatDuration, Units) {
  EXPECT_EQ(format_duration(0.4), "0s");
  EXPECT_EQ(format_duration(42.0), "42s");
  EXPECT_EQ(format_duration(185.0), "3m05s");
  EXPECT_EQ(format_duration(3720.0), "1h02m");
  EXPECT_EQ(format_duration(-1.0), "?");
}

TEST(FormatProgressLine, ShowsJobsVariantsElapsedAndEta) {
  ProgressSnapshot s;
  s.jobs_done = 12;
  s.jobs_total = 40;
  s.variants = {"helm-D", "flat-G"};
  s.variant_fraction = {0.456, 0.3};
  s.elapsed_s = 62.0;
  s.session_fraction = 0.25;  // a quarter done in 62 s: 186 s to go
  EXPECT_EQ(format_progress_line(s),
            "runs 12/40 | helm-D 45% flat-G 30% | 1m02s elapsed, ETA 3m06s");
}

TEST(FormatProgressLine, UnknownEtaAtTheStartAndDropsVariantsWhenTooLong) {
  ProgressSnapshot s;
  s.jobs_total = 4;
  s.variants = {"a-very-long-variant-name", "another-very-long-variant-name"};
  s.variant_fraction = {0.0, 0.0};
  EXPECT_NE(format_progress_line(s).find("ETA ?"), std::string::npos);
  const std::string narrow = format_progress_line(s, 40);
  EXPECT_LE(narrow.size(), 40u);
  EXPECT_EQ(narrow.find("a-very-long"), std::string::npos);
  EXPECT_EQ(narrow.rfind("runs 0/4", 0), 0u);
}

TEST(ProgressPrinter, TerminalRewritesOneLine) {
  std::FILE* file = std::tmpfile();
  ProgressPrinter printer(file, true);
  printer.print("runs 1/4 long line");
  printer.print("runs 2/4");
  printer.finish();
  EXPECT_EQ(read_all(file), "\rruns 1/4 long line\rruns 2/4          \n");
  std::fclose(file);
}

TEST(ProgressPrinter, LogFileGetsWholeLines) {
  std::FILE* file = std::tmpfile();
  ProgressPrinter printer(file, false);
  printer.print("runs 1/4");
  printer.print("runs 2/4");
  printer.finish();
  EXPECT_EQ(read_all(file), "runs 1/4\nruns 2/4\n");
  std::fclose(file);
}

}  // namespace
}  // namespace icosa::coordination::experiments
