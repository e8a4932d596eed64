#include "coordination/experiments/aggregation.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <map>

namespace icosa::coordination::experiments {
namespace {

// Shortest text that reads back as the same double ("0.1", "12", "nan").
std::string number_text(double value) {
  if (std::isnan(value)) return "nan";
  return fmt::format("{}", value);
}

// Display width of UTF-8 text (counts code points, not bytes).
std::size_t display_width(const std::string& text) {
  std::size_t width = 0;
  for (const char c : text) width += (static_cast<unsigned char>(c) & 0xC0) != 0x80 ? 1 : 0;
  return width;
}

std::string pad(const std::string& text, std::size_t width) {
  const std::size_t w = display_width(text);
  return text + std::string(width > w ? width - w : 0, ' ');
}

}  // namespace

const AggregatedCurve* Aggregate::find_curve(const std::string& variant,
                                             const std::string& curve) const {
  for (const auto& c : curves) {
    if (c.variant == variant && c.curve == curve) return &c;
  }
  return nullptr;
}

const AggregatedMetric* Aggregate::find_metric(const std::string& variant,
                                               const std::string& metric) const {
  for (const auto& m : metrics) {
    if (m.variant == variant && m.metric == metric) return &m;
  }
  return nullptr;
}

Aggregate aggregate_runs(const std::vector<std::string>& variants,
                         const std::vector<std::vector<const RunResult*>>& runs) {
  Aggregate aggregate;
  aggregate.variants = variants;
  for (std::size_t v = 0; v < variants.size(); ++v) {
    const auto& variant_runs = v < runs.size() ? runs[v] : std::vector<const RunResult*>{};
    aggregate.runs.push_back(variant_runs.size());

    std::vector<std::string> curve_names;  // first-seen order
    for (const RunResult* run : variant_runs) {
      for (const Curve& curve : run->curves) {
        if (std::find(curve_names.begin(), curve_names.end(), curve.name) == curve_names.end()) {
          curve_names.push_back(curve.name);
        }
      }
    }
    for (const std::string& name : curve_names) {
      std::map<double, std::vector<double>> at_x;  // in run order for each x
      for (const RunResult* run : variant_runs) {
        for (const Curve& curve : run->curves) {
          if (curve.name != name) continue;
          const std::size_t n = std::min(curve.x.size(), curve.y.size());
          for (std::size_t i = 0; i < n; ++i) at_x[curve.x[i]].push_back(curve.y[i]);
        }
      }
      AggregatedCurve aggregated{variants[v], name, {}};
      for (const auto& [x, ys] : at_x) aggregated.points.push_back({x, estimate_mean(ys)});
      aggregate.curves.push_back(std::move(aggregated));
    }

    std::map<std::string, std::vector<double>> metrics;
    for (const RunResult* run : variant_runs) {
      for (const auto& [name, value] : run->metrics) metrics[name].push_back(value);
    }
    for (const auto& [name, values] : metrics) {
      aggregate.metrics.push_back({variants[v], name, estimate_mean(values)});
    }
  }
  return aggregate;
}

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string quoted = "\"";
  for (const char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

std::string curves_csv(const Aggregate& aggregate) {
  std::string out = "variant,curve,x,mean,stderr,n\n";
  for (const auto& curve : aggregate.curves) {
    const std::string prefix = csv_field(curve.variant) + "," + csv_field(curve.curve) + ",";
    for (const auto& p : curve.points) {
      out += prefix + number_text(p.x) + "," + number_text(p.y.mean) + "," +
             number_text(p.y.standard_error) + "," + std::to_string(p.y.n) + "\n";
    }
  }
  return out;
}

std::string summary_csv(const Aggregate& aggregate) {
  std::string out = "variant,metric,mean,stderr,n\n";
  for (const auto& m : aggregate.metrics) {
    out += csv_field(m.variant) + "," + csv_field(m.metric) + "," + number_text(m.value.mean) +
           "," + number_text(m.value.standard_error) + "," + std::to_string(m.value.n) + "\n";
  }
  return out;
}

nlohmann::ordered_json summary_json(const Aggregate& aggregate) {
  nlohmann::ordered_json variants = nlohmann::ordered_json::object();
  for (std::size_t v = 0; v < aggregate.variants.size(); ++v) {
    nlohmann::ordered_json entry;
    entry["runs"] = aggregate.runs[v];
    nlohmann::ordered_json metrics = nlohmann::ordered_json::object();
    for (const auto& m : aggregate.metrics) {
      if (m.variant != aggregate.variants[v]) continue;
      auto finite = [](double x) {
        return std::isfinite(x) ? nlohmann::ordered_json(x) : nlohmann::ordered_json(nullptr);
      };
      metrics[m.metric] = {{"mean", finite(m.value.mean)},
                           {"stderr", finite(m.value.standard_error)},
                           {"n", m.value.n}};
    }
    entry["metrics"] = metrics;
    variants[aggregate.variants[v]] = entry;
  }
  nlohmann::ordered_json json;
  json["variants"] = variants;
  return json;
}

std::string summary_table(const Aggregate& aggregate) {
  std::vector<std::string> metric_names;
  for (const auto& m : aggregate.metrics) {
    if (std::find(metric_names.begin(), metric_names.end(), m.metric) == metric_names.end()) {
      metric_names.push_back(m.metric);
    }
  }
  std::sort(metric_names.begin(), metric_names.end());

  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> header{"variant", "runs"};
  header.insert(header.end(), metric_names.begin(), metric_names.end());
  rows.push_back(header);
  for (std::size_t v = 0; v < aggregate.variants.size(); ++v) {
    std::vector<std::string> row{aggregate.variants[v], std::to_string(aggregate.runs[v])};
    for (const auto& name : metric_names) {
      const AggregatedMetric* m = aggregate.find_metric(aggregate.variants[v], name);
      row.push_back(m == nullptr || m->value.n == 0
                        ? "-"
                        : fmt::format("{:.4g} ± {:.2g}", m->value.mean, m->value.standard_error));
    }
    rows.push_back(row);
  }
  std::vector<std::size_t> widths(header.size(), 0);
  for (const auto& row : rows) {
    for (std::size_t c = 0; c < row.size(); ++c) {
      widths[c] = std::max(widths[c], display_width(row[c]));
    }
  }
  std::string out;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    std::string line;
    for (std::size_t c = 0; c < rows[r].size(); ++c) {
      line += (c == 0 ? "" : "  ") + pad(rows[r][c], widths[c]);
    }
    while (!line.empty() && line.back() == ' ') line.pop_back();
    out += line + "\n";
    if (r == 0) {
      std::size_t total = 0;
      for (const auto w : widths) total += w;
      out += std::string(total + 2 * (widths.size() - 1), '-') + "\n";
    }
  }
  return out;
}

}  // namespace icosa::coordination::experiments
