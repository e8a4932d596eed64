// The runner: parallel == serial, resuming, refusing a changed file, stopping, seeds,
// failures, the outputs and the figures.
#include "tests/support/test_support.hpp"
#include "coordination/experiments/experiment_runner.hpp"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "coordination/experiments/run_record.hpp"
#include "coordination/experiments/run_seed.hpp"
#include "sim/config/config_error.hpp"
#include "tests/coordination/experiments/noisy_curve_kind.hpp"

namespace icosa::coordination::experiments {
namespace {

using testing::noisy_curve_calls;
using testing::NoisyCurveKind;

using icosa::testing::read_text;

class RunnerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    testing::register_noisy_curve_kind();
    std::string pattern = "/tmp/icosa_runner_test_XXXXXX";
    if (mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
    root_ = pattern;
    noisy_curve_calls() = 0;
  }
  void TearDown() override {
    std::error_code ignored;
    std::filesystem::remove_all(root_, ignored);
  }

  static ExperimentFile file(const std::string& params, int runs = 3, int seed = 1) {
    return parse_experiment_file("kind: noisy_curve\nruns: " + std::to_string(runs) + "\nseed: " +
                                     std::to_string(seed) + "\nparams: " + params + "\n",
                                 "exp.yaml");
  }
  static std::unique_ptr<NoisyCurveKind> kind_of(const ExperimentFile& f) {
    auto made = NoisyCurveKind::make(f.params);
    return std::unique_ptr<NoisyCurveKind>(static_cast<NoisyCurveKind*>(made.release()));
  }
  ExperimentOptions options(const std::string& out, int threads = 1) const {
    ExperimentOptions o;
    o.out_dir = root_ / out;
    o.threads = threads;
    o.log = nullptr;
    o.report = nullptr;
    o.plots = false;
    return o;
  }
  ExperimentReport run(const ExperimentFile& f, const ExperimentOptions& o) {
    return run_experiment(f, *kind_of(f), o);
  }

  std::filesystem::path root_;
};

TEST_F(RunnerTest, AggregatesMatchHandComputedValues) {
  // noise 0: every run of "high" has y_i = 10 + i; run_index over runs 0..3 is {0,1,2,3}.
  const ExperimentFile f = file("{noise: 0.0, points: 3}", 4);
  const ExperimentReport report = run(f, options("out"));
  EXPECT_EQ(report.runs_total, 8u);
  EXPECT_EQ(report.runs_done, 8u);
  EXPECT_FALSE(report.interrupted);
  const auto* high = report.aggregate.find_curve("high", "score");
  ASSERT_NE(high, nullptr);
  ASSERT_EQ(high->points.size(), 3u);
  EXPECT_DOUBLE_EQ(high->points[2].y.mean, 12.0);
  EXPECT_DOUBLE_EQ(high->points[2].y.standard_error, 0.0);
  EXPECT_EQ(high->points[2].y.n, 4u);
  const auto* index = report.aggregate.find_metric("low", "run_index");
  ASSERT_NE(index, nullptr);
  EXPECT_DOUBLE_EQ(index->value.mean, 1.5);
  EXPECT_DOUBLE_EQ(index->value.standard_error, std::sqrt(5.0 / 3.0) / 2.0);
  const std::string csv = read_text(root_ / "out" / "curves.csv");
  EXPECT_NE(csv.find("high,score,2,12,0,4\n"), std::string::npos) << csv;
  EXPECT_NE(read_text(root_ / "out" / "summary.csv").find("low,run_index,1.5,"), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(root_ / "out" / "summary.json"));
  EXPECT_TRUE(std::filesystem::exists(root_ / "out" / "experiment.yaml"));
}

TEST_F(RunnerTest, ParallelRunsGiveTheSameResultsAsSerialOnes) {
  const ExperimentFile f = file("{variants: [a, b, c], points: 20}", 6);
  run(f, options("serial", 1));
  run(f, options("parallel", 4));
  for (const char* name : {"curves.csv", "summary.csv", "summary.json"}) {
    EXPECT_EQ(read_text(root_ / "serial" / name), read_text(root_ / "parallel" / name)) << name;
  }
  // The noise makes the runs differ, so the equality above is not trivial.
  const auto a0 = load_run_record(run_record_path(root_ / "serial", "a", 0));
  const auto a1 = load_run_record(run_record_path(root_ / "serial", "a", 1));
  ASSERT_TRUE(a0 && a1);
  EXPECT_NE(a0->result.curves[0].y, a1->result.curves[0].y);
}

TEST_F(RunnerTest, ResumingLoadsFinishedRunsInsteadOfRerunningThem) {
  const ExperimentFile f = file("{points: 10}", 3);
  const ExperimentReport first = run(f, options("out", 2));
  EXPECT_EQ(noisy_curve_calls(), 6);
  const std::string curves = read_text(root_ / "out" / "curves.csv");

  const ExperimentReport again = run(f, options("out", 2));
  EXPECT_EQ(noisy_curve_calls(), 6) << "finished runs were run again";
  EXPECT_EQ(again.runs_loaded, 6u);
  EXPECT_EQ(again.runs_done, 0u);
  EXPECT_EQ(read_text(root_ / "out" / "curves.csv"), curves);

  // More runs: only the new ones run, and the result equals a fresh five-run experiment.
  ExperimentOptions more = options("out", 2);
  more.runs = 5;
  const ExperimentReport extended = run(f, more);
  EXPECT_EQ(noisy_curve_calls(), 6 + 4);
  EXPECT_EQ(extended.runs_loaded, 6u);
  ExperimentOptions fresh = options("fresh", 2);
  fresh.runs = 5;
  run(f, fresh);
  EXPECT_EQ(read_text(root_ / "out" / "curves.csv"), read_text(root_ / "fresh" / "curves.csv"));
  EXPECT_EQ(read_text(root_ / "out" / "summary.csv"), read_text(root_ / "fresh" / "summary.csv"));
}

TEST_F(RunnerTest, StopFinishesTheRunInProgressAndResumeCompletes) {
  const ExperimentFile f = file("{points: 8}", 4);
  std::atomic<bool> stop{false};
  auto kind = kind_of(f);
  kind->on_run_ = [&](const RunContext&) {
    if (noisy_curve_calls() == 3) stop = true;  // like Ctrl-C during the third run
  };
  ExperimentOptions o = options("out", 1);
  o.stop = &stop;
  const ExperimentReport stopped = run_experiment(f, *kind, o);
  EXPECT_TRUE(stopped.interrupted);
  EXPECT_EQ(stopped.runs_done, 3u) << "the run in progress must finish, no new one start";
  EXPECT_EQ(stopped.aggregate.runs, (std::vector<std::size_t>{2, 1}));
  EXPECT_TRUE(std::filesystem::exists(root_ / "out" / "curves.csv"));

  const ExperimentReport resumed = run(f, options("out", 2));
  EXPECT_FALSE(resumed.interrupted);
  EXPECT_EQ(resumed.runs_loaded, 3u);
  EXPECT_EQ(resumed.runs_done, 5u);
  run(f, options("whole", 2));
  EXPECT_EQ(read_text(root_ / "out" / "curves.csv"), read_text(root_ / "whole" / "curves.csv"));
}

TEST_F(RunnerTest, AChangedFileIsRefusedUnlessFresh) {
  run(file("{points: 4}", 2, 1), options("out"));
  const int calls = noisy_curve_calls();
  for (const ExperimentFile& changed : {file("{points: 4}", 2, 2), file("{points: 5}", 2, 1)}) {
    try {
      run(changed, options("out"));
      ADD_FAILURE() << "a changed experiment file was accepted";
    } catch (const sim::config::ConfigError& error) {
      const std::string text = error.what();
      EXPECT_NE(text.find("different version of exp.yaml"), std::string::npos) << text;
      EXPECT_NE(text.find("--fresh"), std::string::npos) << text;
    }
  }
  EXPECT_EQ(noisy_curve_calls(), calls) << "nothing may run before the refusal";
  // Also when only the run files are left (experiment.json deleted).
  std::filesystem::remove(root_ / "out" / "experiment.json");
  EXPECT_THROW(run(file("{points: 4}", 2, 2), options("out")), sim::config::ConfigError);

  ExperimentOptions fresh = options("out");
  fresh.fresh = true;
  const ExperimentReport report = run(file("{points: 4}", 2, 2), fresh);
  EXPECT_EQ(report.runs_loaded, 0u);
  EXPECT_EQ(report.runs_done, 4u);
  EXPECT_NO_THROW(run(file("{points: 4}", 2, 2), options("out")));  // the new version stays
}

// --out ~ --fresh must not delete ~/runs: only a folder of run records is cleared.
TEST_F(RunnerTest, FreshRefusesToDeleteAFolderItDidNotWrite) {
  const auto precious = root_ / "home" / "runs" / "thesis" / "chapter1.tex";
  std::filesystem::create_directories(precious.parent_path());
  std::ofstream(precious) << "years of work\n";
  ExperimentOptions fresh = options("home");
  fresh.fresh = true;
  try {
    run(file("{points: 4}", 2, 1), fresh);
    ADD_FAILURE() << "--fresh deleted a folder it did not write";
  } catch (const sim::config::ConfigError& error) {
    EXPECT_NE(std::string(error.what()).find("refusing to delete"), std::string::npos)
        << error.what();
  }
  EXPECT_TRUE(std::filesystem::exists(precious));
}

TEST_F(RunnerTest, SeedsDifferPerRunAndAreStable) {
  const ExperimentFile f = file("{points: 2}", 5, 9);
  auto kind = kind_of(f);
  std::atomic<int> wrong_out_dir{0};
  kind->on_run_ = [&](const RunContext& context) {
    if (context.out_dir != root_ / "out") ++wrong_out_dir;
  };
  run_experiment(f, *kind, options("out", 2));
  EXPECT_EQ(wrong_out_dir, 0) << "RunContext::out_dir must be the --out folder";
  std::set<std::uint64_t> seeds;
  for (const char* variant : {"low", "high"}) {
    for (int k = 0; k < 5; ++k) {
      const auto record = load_run_record(run_record_path(root_ / "out", variant, k));
      ASSERT_TRUE(record);
      EXPECT_EQ(record->seed, derive_run_seed(9, variant, k));
      EXPECT_EQ(record->result.metrics.at("seed_bits"), static_cast<double>(record->seed >> 11))
          << "the kind must receive the recorded seed";
      seeds.insert(record->seed);
    }
  }
  EXPECT_EQ(seeds.size(), 10u);
}

TEST_F(RunnerTest, AFailingRunNamesItselfAndKeepsEarlierRuns) {
  const ExperimentFile f = file("{fail_variant: high}", 3);
  try {
    run(f, options("out", 1));
    ADD_FAILURE() << "the failure was swallowed";
  } catch (const std::runtime_error& error) {
    const std::string text = error.what();
    EXPECT_NE(text.find("variant 'high' run 0"), std::string::npos) << text;
    EXPECT_NE(text.find("deliberate failure"), std::string::npos) << text;
  }
  EXPECT_TRUE(std::filesystem::exists(run_record_path(root_ / "out", "low", 0)));
  EXPECT_EQ(noisy_curve_calls(), 2) << "no run may start after a failure";
}

TEST_F(RunnerTest, ProgressLineAndSummaryTable) {
  const ExperimentFile f = file("{points: 3}", 2);
  std::FILE* log = std::tmpfile();
  std::FILE* out = std::tmpfile();
  ExperimentOptions o = options("out", 2);
  o.log = log;
  o.log_is_terminal = false;
  o.report = out;
  run(f, o);
  auto read = [](std::FILE* file) {
    std::rewind(file);
    std::string text;
    for (int c; (c = std::fgetc(file)) != EOF;) text += static_cast<char>(c);
    return text;
  };
  const std::string log_text = read(log);
  EXPECT_NE(log_text.find("runs 4/4 | low 100% high 100% |"), std::string::npos) << log_text;
  EXPECT_EQ(log_text.find('\r'), std::string::npos) << "no carriage returns in a log file";
  const std::string table = read(out);
  EXPECT_NE(table.find("variant  runs  final"), std::string::npos) << table;
  EXPECT_NE(table.find("wrote"), std::string::npos) << table;
  std::fclose(log);
  std::fclose(out);
}

TEST_F(RunnerTest, WithoutGnuplotTheCsvsAndScriptsAreWrittenAndOneWarning) {
  ExperimentOptions o = options("out", 2);
  o.plots = true;
  o.gnuplot = "/nonexistent/gnuplot";
  const ExperimentReport report = run(file("{points: 3}", 2), o);
  ASSERT_EQ(report.warnings.size(), 1u);
  EXPECT_NE(report.warnings[0].find("apt-get install gnuplot-nox"), std::string::npos);
  EXPECT_TRUE(report.plots.empty());
  EXPECT_TRUE(std::filesystem::exists(root_ / "out" / "curves.csv"));
  EXPECT_TRUE(std::filesystem::exists(root_ / "out" / "score_plot.gp"));
  EXPECT_FALSE(std::filesystem::exists(root_ / "out" / "score_plot.png"));
}

TEST_F(RunnerTest, PlotsAreDrawnWhenGnuplotExists) {
  ExperimentOptions o = options("out", 2);
  o.plots = true;
  const ExperimentReport report = run(file("{points: 6}", 3), o);
  if (report.plots.empty() && !report.warnings.empty() &&
      report.warnings[0].find("gnuplot not found") != std::string::npos) {
    GTEST_SKIP() << "gnuplot is not installed (apt-get install gnuplot-nox)";
  }
  EXPECT_TRUE(report.warnings.empty()) << report.warnings[0];
  ASSERT_EQ(report.plots.size(), 1u);
  EXPECT_EQ(report.plots[0], root_ / "out" / "score_plot.png");
  EXPECT_GT(std::filesystem::file_size(report.plots[0]), 1000u);
  EXPECT_TRUE(std::filesystem::exists(root_ / "out" / "score_plot.gp"));
  EXPECT_TRUE(std::filesystem::exists(root_ / "out" / "score_plot.dat"));
}

}  // namespace
}  // namespace icosa::coordination::experiments
