#include "coordination/helm/helm_experiments.hpp"

#include "sim/config/parameter_reader.hpp"

#include <memory>
#include <stdexcept>

#include "coordination/experiments/experiment_kind.hpp"
#include "coordination/rewards/reward_kind.hpp"

namespace icosa::coordination::helm {

namespace {

using sim::config::ParameterReader;

// A number in (0, 1] (open_low) or [0, 1].
double in_unit(ParameterReader& params, const char* key, double fallback, bool open_low) {
  const double value = params.get(key, fallback);
  if (!(value <= 1.0) || (open_low ? !(value > 0.0) : !(value >= 0.0))) {
    params.field(key).fail(open_low ? "must be in (0, 1]" : "must be in [0, 1]");
  }
  return value;
}

// poi_positions: [x0, y0, x1, y1, ...] inside the field, instead of layout and pois.
void read_poi_positions(ParameterReader& params, AbstractPoiSpec& s) {
  const sim::config::YamlField positions =
      params.get_field("poi_positions", sim::config::expected_kind<std::vector<double>>());
  if (!positions.defined()) return;
  if (params.has("layout") || params.has("pois")) {
    positions.fail("poi_positions replaces layout and pois: give one or the other");
  }
  const auto xy = positions.as<std::vector<double>>();
  if (xy.empty() || xy.size() % 2 != 0) positions.fail("needs x, y pairs: [x0, y0, x1, y1, ...]");
  for (std::size_t i = 0; i < xy.size(); i += 2) {
    if (xy[i] < 0 || xy[i] > s.width || xy[i + 1] < 0 || xy[i + 1] > s.height) {
      positions.fail("POI " + std::to_string(i / 2) + " lies outside the field");
    }
    s.positions.push_back({{xy[i], xy[i + 1]}, 1.0});
  }
  s.pois = s.positions.size();
}

void read_speed_by_heading(ParameterReader& params, AbstractPoiSpec& s) {
  s.speed_by_heading = params.get<std::vector<double>>("speed_by_heading", {});
  if (s.speed_by_heading.empty() && !params.has("speed_by_heading")) return;
  const sim::config::YamlField by_heading = params.field("speed_by_heading");
  if (s.speed_by_heading.size() < 2) by_heading.fail("needs a speed for at least 2 headings");
  for (const double v : s.speed_by_heading) {
    if (!(v >= 0.0)) by_heading.fail("speeds must not be negative");
  }
}

// The field, its POIs and how the robots move.
AbstractPoiSpec read_domain(ParameterReader& params) {
  AbstractPoiSpec s;
  s.width = params.get_positive("width", s.width);
  s.height = params.get_positive("height", s.height);
  s.robots = static_cast<std::size_t>(params.get_at_least("robots", 4, 1));
  s.pois = static_cast<std::size_t>(params.get_at_least("pois", 4, 1));
  const auto layout = params.get_field("layout", "a POI layout name", to_string(s.layout));
  if (layout.defined()) s.layout = domains::parse_poi_layout(layout);
  read_poi_positions(params, s);
  s.beta = params.get_positive("beta", s.beta);
  s.speed = params.get_positive("speed", s.speed);
  read_speed_by_heading(params, s);
  s.turn_rad = params.get_positive("turn_rad", s.turn_rad);
  if (s.turn_rad > 3.14159) params.field("turn_rad").fail("must be below pi");
  s.steps = params.get_at_least("steps", s.steps, 1);
  s.start_radius = params.get("start_radius", s.start_radius);
  if (!(s.start_radius >= 0.0)) params.field("start_radius").fail("must not be negative");
  s.density_radius = params.get_positive("density_radius", s.beta);
  return s;
}

TeamLearningParams read_learning(ParameterReader& params) {
  TeamLearningParams l;
  l.episodes = params.get_at_least("episodes", l.episodes, 1);
  l.eval_every = params.get_at_least("eval_every", l.eval_every, 1);
  l.final_evals = params.get_at_least("final_evals", l.final_evals, 1);
  l.sarsa.alpha = in_unit(params, "alpha", l.sarsa.alpha, true);
  // helm_alpha and flat_alpha default to alpha
  const bool helm_alpha = params.has("helm_alpha");
  const double helm = in_unit(params, "helm_alpha", l.sarsa.alpha, true);
  if (helm_alpha) l.helm_alpha = helm;
  const bool flat_alpha = params.has("flat_alpha");
  const double flat = in_unit(params, "flat_alpha", l.sarsa.alpha, true);
  if (flat_alpha) l.flat_alpha = flat;
  l.sarsa.gamma = in_unit(params, "gamma", l.sarsa.gamma, false);
  l.sarsa.epsilon = in_unit(params, "epsilon", l.sarsa.epsilon, false);
  l.epsilon_final = in_unit(params, "epsilon_final", l.epsilon_final, false);
  l.sarsa.initial_q = params.get("initial_q", l.sarsa.initial_q);
  return l;
}

std::vector<std::string> read_variants(ParameterReader& params) {
  const sim::config::YamlField variants = params.get_field(
      "variants", "a list of variants", "[helm-D, helm-G, helm-L, flat-D, flat-G, flat-L]");
  if (!variants.defined()) return {"helm-D", "helm-G", "helm-L", "flat-D", "flat-G", "flat-L"};
  variants.expect_sequence();
  if (variants.size() == 0) variants.fail("needs at least one variant");
  std::vector<std::string> names;
  for (std::size_t k = 0; k < variants.size(); ++k) {
    const auto name = variants.item(k).as<std::string>();
    try {
      team_variant_from_string(name);
    } catch (const std::invalid_argument& e) {
      variants.item(k).fail(e.what());
    }
    names.push_back(name);
  }
  return names;
}

}  // namespace

HelmExperimentParams parse_helm_params(const sim::config::YamlField& fields) {
  ParameterReader params(fields);
  HelmExperimentParams out;
  out.spec = read_domain(params);
  out.learning = read_learning(params);
  out.variants = read_variants(params);
  out.figure = params.get<std::string>("figure", out.figure);
  out.save_policy = params.get<std::string>("save_policy", "");
  params.reject_unread("this experiment");
  // Fail now, not after the runs, on a spec the domain rejects.
  try {
    AbstractPoiDomain check(out.spec, make_abstract_pois(out.spec, 1));
  } catch (const std::invalid_argument& e) {
    fields.fail(e.what());
  }
  return out;
}

std::filesystem::path policy_path_for(const std::string& save_policy, const std::string& variant) {
  std::string path = save_policy;
  const std::string token = "{variant}";
  if (const auto at = path.find(token); at != std::string::npos) {
    path.replace(at, token.size(), variant);
    return path;
  }
  std::filesystem::path p(path);
  const std::string ext = p.has_extension() ? p.extension().string() : ".json";
  return p.parent_path() / (p.stem().string() + "_" + variant + ext);
}

namespace {

class AbstractPoiExperiment final : public experiments::ExperimentKind {
 public:
  explicit AbstractPoiExperiment(HelmExperimentParams params) : params_(std::move(params)) {}

  std::vector<std::string> variants() const override { return params_.variants; }

  experiments::RunResult run(const experiments::RunContext& context) const override {
    const TeamVariant variant = team_variant_from_string(context.variant);
    TeamLearningOutput out = run_team_learning(params_.spec, params_.learning, variant,
                                               context.seed, context.progress, context.layout_seed);
    if (!params_.save_policy.empty() && context.run_index == 0) {
      // a relative path lies in the experiment's output folder (--out)
      const auto path = context.out_dir / policy_path_for(params_.save_policy, context.variant);
      if (out.helm) out.helm->save(path);
      if (out.flat) out.flat->save(path);
    }
    experiments::RunResult result;
    result.curves.push_back({"score", out.episodes, out.score});
    result.curves.push_back({"pois_observed", out.episodes, out.pois_observed});
    result.metrics["final_score"] = out.final_score;
    result.metrics["final_pois_observed"] = out.final_pois_observed;
    result.metrics["final_redundant_robots"] = out.final_redundant_robots;
    result.metrics["convergence_episode"] = out.convergence_episode;
    return result;
  }

  std::vector<experiments::PlotSpec> plots() const override {
    const std::string setting = std::to_string(params_.spec.robots) + " robots, " +
                                std::to_string(params_.spec.pois) + " POIs (" +
                                to_string(params_.spec.layout) + ")";
    return {
        {params_.figure + "_score", "Score (sum of G over an episode), " + setting,
         "learning episodes", "score", "score"},
        {params_.figure + "_pois_observed", "POIs observed at the end of an episode, " + setting,
         "learning episodes", "POIs observed", "pois_observed"},
    };
  }

 private:
  HelmExperimentParams params_;
};

}  // namespace

void register_helm_experiments() {
  experiments::register_experiment_kind("abstract_poi", [](const sim::config::YamlField& params) {
    return std::make_unique<AbstractPoiExperiment>(parse_helm_params(params));
  });
}

}  // namespace icosa::coordination::helm
