#pragma once

// A test-only experiment kind: a noisy but deterministic curve from the run seed.
//   params: {variants: [low, high], points: 5, noise: 1.0, fail_variant: ""}
// Variant v's curve "score" is y_i = 10 v + i + noise * N(0, 1) at x_i = i; its metrics are
// the last y ("final"), the run index and the seed's top 53 bits ("seed_bits").

#include <atomic>
#include <functional>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "coordination/experiments/experiment_kind.hpp"

namespace icosa::coordination::experiments::testing {

inline std::atomic<int>& noisy_curve_calls() {
  static std::atomic<int> calls{0};
  return calls;
}

class NoisyCurveKind : public experiments::ExperimentKind {
 public:
  std::vector<std::string> variants_{"low", "high"};
  int points_ = 5;
  double noise_ = 1.0;
  std::string fail_variant_;
  std::function<void(const experiments::RunContext&)>
      on_run_;  // test hook, called at the start of run()

  static std::unique_ptr<experiments::ExperimentKind> make(const sim::config::YamlField& params) {
    params.expect_keys({"variants", "points", "noise", "fail_variant"});
    auto kind = std::make_unique<NoisyCurveKind>();
    if (const auto f = params.child("variants"); f.defined()) {
      kind->variants_ = f.as<std::vector<std::string>>();
    }
    if (const auto f = params.child("points"); f.defined()) {
      kind->points_ = f.as<int>();
      if (kind->points_ < 1) f.fail("points must be at least 1");
    }
    if (const auto f = params.child("noise"); f.defined()) kind->noise_ = f.as<double>();
    if (const auto f = params.child("fail_variant"); f.defined()) {
      kind->fail_variant_ = f.as<std::string>();
    }
    return kind;
  }

  std::vector<std::string> variants() const override { return variants_; }

  experiments::RunResult run(const experiments::RunContext& context) const override {
    noisy_curve_calls().fetch_add(1);
    if (on_run_) on_run_(context);
    if (context.variant == fail_variant_) throw std::runtime_error("deliberate failure");
    std::size_t v = 0;
    while (variants_[v] != context.variant) ++v;
    std::mt19937_64 rng(context.seed);
    std::normal_distribution<double> normal(0.0, 1.0);
    experiments::Curve curve{"score", {}, {}};
    for (int i = 0; i < points_; ++i) {
      curve.x.push_back(i);
      curve.y.push_back(10.0 * static_cast<double>(v) + i + noise_ * normal(rng));
      context.progress(static_cast<double>(i + 1) / points_);
    }
    experiments::RunResult result;
    result.metrics["final"] = curve.y.back();
    result.metrics["run_index"] = context.run_index;
    result.metrics["seed_bits"] = static_cast<double>(context.seed >> 11);
    result.curves.push_back(std::move(curve));
    return result;
  }

  std::vector<experiments::PlotSpec> plots() const override {
    return {
        experiments::PlotSpec{"score_plot", "Score of the test kind", "episode", "score", "score"}};
  }
};

inline void register_noisy_curve_kind() {
  register_experiment_kind("noisy_curve", &NoisyCurveKind::make);
}

}  // namespace icosa::coordination::experiments::testing
