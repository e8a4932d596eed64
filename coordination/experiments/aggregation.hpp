#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "coordination/experiments/experiment_kind.hpp"
#include "coordination/experiments/statistics.hpp"

namespace icosa::coordination::experiments {

// Mean and standard error over runs of one curve of one variant at each x. Points are
// matched across runs by their x value (so runs with different lengths still aggregate;
// n says how many runs had that x) and sorted by x.
struct CurvePoint {
  double x = 0.0;
  Estimate y;
};
struct AggregatedCurve {
  std::string variant;
  std::string curve;
  std::vector<CurvePoint> points;
};
struct AggregatedMetric {
  std::string variant;
  std::string metric;
  Estimate value;
};

struct Aggregate {
  std::vector<std::string> variants;      // in the kind's order
  std::vector<AggregatedCurve> curves;    // by variant, then curve in first-seen order
  std::vector<AggregatedMetric> metrics;  // by variant, then metric name
  std::vector<std::size_t> runs;          // runs aggregated per variant

  const AggregatedCurve* find_curve(const std::string& variant, const std::string& curve) const;
  const AggregatedMetric* find_metric(const std::string& variant, const std::string& metric) const;
};

// runs[v]: the finished runs of variants[v], in run-index order (the order is what makes
// the sums, and so the outputs, identical however the runs were scheduled).
Aggregate aggregate_runs(const std::vector<std::string>& variants,
                         const std::vector<std::vector<const RunResult*>>& runs);

// curves.csv, long format: variant,curve,x,mean,stderr,n
std::string curves_csv(const Aggregate& aggregate);
// summary.csv: variant,metric,mean,stderr,n
std::string summary_csv(const Aggregate& aggregate);
// summary.json: {"variants": {"<variant>": {"runs": n, "metrics": {"<m>": {mean, stderr, n}}}}}
nlohmann::ordered_json summary_json(const Aggregate& aggregate);
// A plain-text table, one row per variant, one column per metric ("mean ± stderr").
std::string summary_table(const Aggregate& aggregate);

// Quotes a CSV field when it holds a comma, a quote or a line break.
std::string csv_field(const std::string& text);

}  // namespace icosa::coordination::experiments
