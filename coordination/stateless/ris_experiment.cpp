#include "coordination/stateless/ris_experiment.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace icosa::coordination::stateless {
namespace {

std::string percent_label(double level) {
  return fmt::format("info_{}", static_cast<int>(std::lround(level * 100.0)));
}

}  // namespace

RisVariant parse_ris_variant(const sim::config::YamlField& field) {
  const auto name = field.as<std::string>();
  if (name == "G") return {name, rewards::RewardKind::global, InformationMode::full};
  if (name == "L") return {name, rewards::RewardKind::local, InformationMode::full};
  if (name == "D") return {name, rewards::RewardKind::difference, InformationMode::full};
  if (name == "D+RIS") return {name, rewards::RewardKind::difference, InformationMode::ris};
  if (name == "D-random") return {name, rewards::RewardKind::difference, InformationMode::random};
  field.fail("unknown variant '" + name + "': use G, L, D, D+RIS or D-random");
}

double tail_mean(const std::vector<double>& values, double window) {
  if (values.empty()) return 0.0;
  const auto count = std::clamp<std::size_t>(
      static_cast<std::size_t>(std::ceil(window * static_cast<double>(values.size()))), 1,
      values.size());
  return std::accumulate(values.end() - static_cast<std::ptrdiff_t>(count), values.end(), 0.0) /
         static_cast<double>(count);
}

RisExperiment::RisExperiment(sim::config::ParameterReader& params, std::string figure,
                             std::string title)
    : figure_(std::move(figure)), title_(std::move(title)) {
  const auto variants =
      params.get_field("variants", "a list of variants", "[D, D+RIS, G, D-random]");
  if (variants.defined()) {
    variants.expect_sequence();
    for (std::size_t k = 0; k < variants.size(); ++k) {
      variants_.push_back(parse_ris_variant(variants.item(k)));
      for (std::size_t j = 0; j < k; ++j) {
        if (variants_[j].name == variants_[k].name) {
          variants.item(k).fail("variant '" + variants_[k].name + "' is listed twice");
        }
      }
    }
  } else {
    for (const char* name : {"D", "D+RIS", "G", "D-random"}) {
      variants_.push_back(parse_ris_variant(sim::config::YamlField::load_string(name, "default")));
    }
  }
  if (variants_.empty()) variants.fail("needs at least one variant");
  const auto levels =
      params.get_field("information_levels", sim::config::expected_kind<std::vector<double>>(),
                       "[0.1, 0.2, ..., 0.9]");
  levels_ = levels.defined() ? levels.as<std::vector<double>>()
                             : std::vector<double>{0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9};
  for (const double level : levels_) {
    if (!(level > 0.0 && level <= 1.0)) levels.fail("levels must be in (0, 1]");
  }
  schedule_.episodes = params.get_at_least("episodes", schedule_.episodes, 1);
  schedule_.eval_every = params.get_at_least("eval_every", schedule_.eval_every, 1);
  schedule_.final_window = params.get("final_window", schedule_.final_window);
  if (!(schedule_.final_window > 0.0 && schedule_.final_window <= 1.0)) {
    params.field("final_window").fail("must be in (0, 1]");
  }
}

std::vector<std::string> RisExperiment::variants() const {
  std::vector<std::string> names;
  for (const auto& v : variants_) names.push_back(v.name);
  return names;
}

std::vector<experiments::PlotSpec> RisExperiment::plots() const {
  return {
      experiments::PlotSpec{figure_ + "_information", title_ + ": converged G against information",
                            "information fraction |visible| / |L|", "converged G", "information"},
      experiments::PlotSpec{figure_ + "_learning", title_ + ": learning", "episode",
                            "G of the greedy policy", "learning"}};
}

experiments::RunResult RisExperiment::run(const experiments::RunContext& context) const {
  const auto found = std::find_if(variants_.begin(), variants_.end(),
                                  [&](const RisVariant& v) { return v.name == context.variant; });
  if (found == variants_.end()) {
    throw std::invalid_argument("unknown variant '" + context.variant + "'");
  }
  const RisVariant& variant = *found;
  std::mt19937_64 rng(context.seed);
  experiments::RunResult result;
  if (variant.information != InformationMode::random) {
    const LearnOutcome outcome = learn(variant.reward, variant.information, 1.0, rng,
                                       [&](double f) { context.progress(f); });
    result.curves.push_back({"learning", outcome.episodes, outcome.g});
    const double x = variant.information == InformationMode::ris ? ris_information_x() : 1.0;
    result.curves.push_back({"information", {x}, {outcome.converged_g}});
    result.metrics["final_G"] = outcome.converged_g;
    result.metrics["information_fraction"] = outcome.information_fraction;
    if (outcome.pois_observed >= 0.0) result.metrics["pois_observed"] = outcome.pois_observed;
    context.progress(1.0);
    return result;
  }
  experiments::Curve information{"information", {}, {}};
  for (std::size_t k = 0; k < levels_.size(); ++k) {
    const double level = levels_[k];
    const auto per_level = [&](double f) {
      context.progress((static_cast<double>(k) + f) / static_cast<double>(levels_.size()));
    };
    const LearnOutcome outcome =
        learn(variant.reward, InformationMode::random, level, rng, per_level);
    const std::string label = percent_label(level);
    result.curves.push_back({"learning_" + label, outcome.episodes, outcome.g});
    information.x.push_back(random_information_x(level));
    information.y.push_back(outcome.converged_g);
    result.metrics["final_G_" + label] = outcome.converged_g;
    result.metrics["information_fraction_" + label] = outcome.information_fraction;
    if (outcome.pois_observed >= 0.0)
      result.metrics["pois_observed_" + label] = outcome.pois_observed;
  }
  result.curves.push_back(std::move(information));
  context.progress(1.0);
  return result;
}

}  // namespace icosa::coordination::stateless
