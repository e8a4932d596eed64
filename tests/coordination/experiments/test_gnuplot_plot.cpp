// Figures: the data blocks and the editable gnuplot script; the PNG when gnuplot exists.
#include "tests/support/test_support.hpp"
#include "coordination/experiments/gnuplot_plot.hpp"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <fstream>
#include <sstream>

namespace icosa::coordination::experiments {
namespace {

using icosa::testing::read_text;

class TempDir {
 public:
  TempDir() {
    std::string pattern = "/tmp/icosa_plot_test_XXXXXX";
    if (mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
    path_ = pattern;
  }
  ~TempDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

Aggregate two_variants(std::size_t points) {
  std::vector<RunResult> runs(4);
  for (int r = 0; r < 4; ++r) {
    Curve curve{"G", {}, {}};
    for (std::size_t i = 0; i < points; ++i) {
      curve.x.push_back(static_cast<double>(i));
      curve.y.push_back(static_cast<double>(i) + r);
    }
    runs[static_cast<std::size_t>(r)].curves.push_back(curve);
  }
  return aggregate_runs({"helm_D", "flat \"G\""}, {{&runs[0], &runs[1]}, {&runs[2], &runs[3]}});
}

// Single-quoted: gnuplot takes the text literally (no `command` substitution, no escapes); a
// single quote inside is doubled, a line break becomes a space.
TEST(GnuplotString, QuotesSoThatTheTextStaysText) {
  EXPECT_EQ(gnuplot_string("a \"b\" \\c"), "'a \"b\" \\c'");
  EXPECT_EQ(gnuplot_string("it's `x`\n"), "'it''s `x` '");
}

TEST(WritePlotScript, OneDataBlockPerVariantAndErrorBars) {
  TempDir dir;
  const PlotSpec spec{"fig", "Global reward", "episode", "G", "G"};
  const auto files = write_plot_script(dir.path(), spec, two_variants(3));
  ASSERT_TRUE(files);
  const std::string data = read_text(files->data);
  // helm_D: runs y = i and i + 1: mean i + 0.5, se = 0.5
  EXPECT_NE(data.find("# helm_D\n0 0.5 0.5\n1 1.5 0.5\n2 2.5 0.5\n\n\n# flat \"G\"\n0 2.5 0.5\n"),
            std::string::npos)
      << data;
  const std::string script = read_text(files->script);
  EXPECT_NE(script.find("set terminal pngcairo"), std::string::npos);
  EXPECT_NE(script.find("set output 'fig.png'"), std::string::npos);
  EXPECT_NE(script.find("index 0 using 1:2:3 with yerrorlines"), std::string::npos) << script;
  EXPECT_NE(script.find("title 'flat \"G\"'"), std::string::npos) << script;
  EXPECT_EQ(script.find(dir.path().string()), std::string::npos) << "paths must be relative";
}

TEST(WritePlotScript, ManyPointsGetABand) {
  TempDir dir;
  const auto files =
      write_plot_script(dir.path(), PlotSpec{"fig", "t", "x", "y", "G"}, two_variants(100));
  ASSERT_TRUE(files);
  EXPECT_NE(read_text(files->script).find("using 1:($2-$3):($2+$3) with filledcurves"),
            std::string::npos);
}

TEST(WritePlotScript, NothingWhenNoVariantHasTheCurve) {
  TempDir dir;
  EXPECT_FALSE(
      write_plot_script(dir.path(), PlotSpec{"fig", "t", "x", "y", "nope"}, two_variants(3)));
}

TEST(RunGnuplot, DrawsThePng) {
  const auto gnuplot = find_gnuplot();
  if (!gnuplot) GTEST_SKIP() << "gnuplot is not installed (apt-get install gnuplot-nox)";
  TempDir dir;
  const auto files =
      write_plot_script(dir.path(), PlotSpec{"fig", "t", "x", "y", "G"}, two_variants(5));
  ASSERT_TRUE(files);
  EXPECT_EQ(run_gnuplot(*gnuplot, *files), "");
  ASSERT_TRUE(std::filesystem::exists(files->png));
  std::ifstream png(files->png, std::ios::binary);
  char magic[8] = {};
  png.read(magic, 8);
  EXPECT_EQ(std::string(magic + 1, 3), "PNG");
  EXPECT_GT(std::filesystem::file_size(files->png), 1000u);
}

// gnuplot runs `commands` found in double-quoted strings: a title or file name from a user must
// stay text (single quotes, a quote inside doubled).
TEST(RunGnuplot, BackquotesAndQuotesInTitlesStayText) {
  const auto gnuplot = find_gnuplot();
  if (!gnuplot) GTEST_SKIP() << "gnuplot is not installed (apt-get install gnuplot-nox)";
  TempDir dir;
  const auto marker = dir.path() / "ran";
  const std::string title = "it's `touch " + marker.string() + "`";
  const auto files =
      write_plot_script(dir.path(), PlotSpec{"fig", title, "x", "y", "G"}, two_variants(5));
  ASSERT_TRUE(files);
  EXPECT_NE(read_text(files->script).find("set title 'it''s `touch "), std::string::npos);
  EXPECT_EQ(run_gnuplot(*gnuplot, *files), "");
  EXPECT_TRUE(std::filesystem::exists(files->png));
  EXPECT_FALSE(std::filesystem::exists(marker)) << "the title ran a shell command";
}

TEST(RunGnuplot, ABrokenScriptIsReported) {
  const auto gnuplot = find_gnuplot();
  if (!gnuplot) GTEST_SKIP() << "gnuplot is not installed (apt-get install gnuplot-nox)";
  TempDir dir;
  const auto files =
      write_plot_script(dir.path(), PlotSpec{"fig", "t", "x", "y", "G"}, two_variants(5));
  ASSERT_TRUE(files);
  std::ofstream(files->script) << "plot 'fig.dat' using 1:2 with nonsense_style\n";
  const std::string problem = run_gnuplot(*gnuplot, *files);
  EXPECT_NE(problem.find("gnuplot failed"), std::string::npos) << problem;
}

}  // namespace
}  // namespace icosa::coordination::experiments
