// Aggregating runs: per variant and curve, mean and standard error at each x; metrics;
// the CSV/JSON outputs and the summary table.
#include "coordination/experiments/aggregation.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace icosa::coordination::experiments {
namespace {

RunResult run_with(std::vector<double> x, std::vector<double> y, double final_value) {
  RunResult r;
  r.curves.push_back(Curve{"G", std::move(x), std::move(y)});
  r.metrics["final_G"] = final_value;
  return r;
}

TEST(AggregateRuns, MeanAndStandardErrorAtEachX) {
  const RunResult a = run_with({0, 1}, {1.0, 10.0}, 1.0);
  const RunResult b = run_with({0, 1}, {3.0, 20.0}, 2.0);
  const RunResult c = run_with({0, 1}, {5.0, 30.0}, 6.0);
  const Aggregate agg = aggregate_runs({"D"}, {{&a, &b, &c}});
  const AggregatedCurve* g = agg.find_curve("D", "G");
  ASSERT_NE(g, nullptr);
  ASSERT_EQ(g->points.size(), 2u);
  // x = 0: {1, 3, 5}: mean 3, s = 2, se = 2 / sqrt(3)
  EXPECT_DOUBLE_EQ(g->points[0].x, 0.0);
  EXPECT_DOUBLE_EQ(g->points[0].y.mean, 3.0);
  EXPECT_DOUBLE_EQ(g->points[0].y.standard_error, 2.0 / std::sqrt(3.0));
  // x = 1: {10, 20, 30}: mean 20, s = 10, se = 10 / sqrt(3)
  EXPECT_DOUBLE_EQ(g->points[1].y.mean, 20.0);
  EXPECT_DOUBLE_EQ(g->points[1].y.standard_error, 10.0 / std::sqrt(3.0));
  EXPECT_EQ(g->points[1].y.n, 3u);
  // metric {1, 2, 6}: mean 3, squared deviations 4 + 1 + 9 = 14, s = sqrt(7), se = sqrt(7/3)
  const AggregatedMetric* m = agg.find_metric("D", "final_G");
  ASSERT_NE(m, nullptr);
  EXPECT_DOUBLE_EQ(m->value.mean, 3.0);
  EXPECT_DOUBLE_EQ(m->value.standard_error, std::sqrt(7.0 / 3.0));
  EXPECT_EQ(agg.runs, std::vector<std::size_t>{3});
}

TEST(AggregateRuns, RunsOfDifferentLengthsMatchByX) {
  const RunResult a = run_with({0, 1, 2}, {1.0, 2.0, 3.0}, 0.0);
  const RunResult b = run_with({0, 2}, {3.0, 5.0}, 0.0);
  const Aggregate agg = aggregate_runs({"v"}, {{&a, &b}});
  const auto& points = agg.find_curve("v", "G")->points;
  ASSERT_EQ(points.size(), 3u);
  EXPECT_DOUBLE_EQ(points[0].y.mean, 2.0);
  EXPECT_EQ(points[1].y.n, 1u);
  EXPECT_DOUBLE_EQ(points[1].y.mean, 2.0);
  EXPECT_DOUBLE_EQ(points[2].y.mean, 4.0);
}

TEST(AggregateRuns, VariantsStaySeparate) {
  const RunResult a = run_with({0}, {1.0}, 1.0);
  const RunResult b = run_with({0}, {100.0}, 100.0);
  const Aggregate agg = aggregate_runs({"L", "D"}, {{&a}, {&b}});
  EXPECT_DOUBLE_EQ(agg.find_curve("L", "G")->points[0].y.mean, 1.0);
  EXPECT_DOUBLE_EQ(agg.find_curve("D", "G")->points[0].y.mean, 100.0);
  EXPECT_DOUBLE_EQ(agg.find_metric("D", "final_G")->value.mean, 100.0);
}

TEST(AggregateOutputs, CurvesCsvIsLongFormat) {
  const RunResult a = run_with({0, 1}, {1.0, 10.0}, 1.0);
  const RunResult b = run_with({0, 1}, {3.0, 20.0}, 2.0);
  const Aggregate agg = aggregate_runs({"helm-D"}, {{&a, &b}});
  const std::string csv = curves_csv(agg);
  // x=0: {1,3}: mean 2, se = sqrt(2)/sqrt(2) = 1; x=1: {10,20}: mean 15, se = 5
  EXPECT_EQ(csv,
            "variant,curve,x,mean,stderr,n\n"
            "helm-D,G,0,2,1,2\n"
            "helm-D,G,1,15,5,2\n");
  EXPECT_EQ(summary_csv(agg),
            "variant,metric,mean,stderr,n\n"
            "helm-D,final_G,1.5,0.5,2\n");
  const auto json = summary_json(agg);
  EXPECT_DOUBLE_EQ(json["variants"]["helm-D"]["metrics"]["final_G"]["mean"].get<double>(), 1.5);
  EXPECT_EQ(json["variants"]["helm-D"]["runs"].get<int>(), 2);
}

TEST(AggregateOutputs, CsvQuotesAwkwardNames) {
  EXPECT_EQ(csv_field("plain"), "plain");
  EXPECT_EQ(csv_field("a,b"), "\"a,b\"");
  EXPECT_EQ(csv_field("say \"hi\""), "\"say \"\"hi\"\"\"");
}

TEST(AggregateOutputs, SummaryTableHasOneRowPerVariant) {
  const RunResult a = run_with({0}, {1.0}, 1.0);
  const RunResult b = run_with({0}, {1.0}, 3.0);
  const Aggregate agg = aggregate_runs({"flat-G", "helm-D"}, {{&a, &b}, {&b}});
  const std::string table = summary_table(agg);
  EXPECT_NE(table.find("variant"), std::string::npos);
  EXPECT_NE(table.find("final_G"), std::string::npos);
  EXPECT_NE(table.find("flat-G   2     2 ± 1"), std::string::npos) << table;
  EXPECT_NE(table.find("helm-D   1     3 ± 0"), std::string::npos) << table;
}

}  // namespace
}  // namespace icosa::coordination::experiments
