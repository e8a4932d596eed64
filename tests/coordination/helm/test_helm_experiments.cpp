#include "coordination/helm/helm_experiments.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "coordination/experiments/experiment_kind.hpp"
#include "coordination/helm/abstract_poi_domain.hpp"
#include "coordination/helm/helm_policy.hpp"
#include "sim/config/config_error.hpp"

namespace icosa::coordination::helm {
namespace {

sim::config::YamlField params_of(const std::string& text) {
  return sim::config::YamlField::load_string(text, "test.yaml").child("params");
}

TEST(HelmExperiments, KindRunsVariantsAndSavesThePolicyOfRunZero) {
  register_helm_experiments();
  const auto folder =
      std::filesystem::temp_directory_path() / ("icosa_helm_exp_" + std::to_string(::getpid()));
  const auto kind = experiments::make_experiment_kind(
      "abstract_poi", params_of("params:\n  robots: 3\n  pois: 3\n  steps: 50\n  episodes: 6\n"
                                "  eval_every: 3\n  final_evals: 1\n  variants: [helm-D, flat-G]\n"
                                "  save_policy: policies/policy_{variant}.json\n"));
  EXPECT_EQ(kind->variants(), (std::vector<std::string>{"helm-D", "flat-G"}));
  EXPECT_EQ(kind->plots().size(), 2u);
  experiments::RunContext context;
  context.variant = "helm-D";
  context.seed = 5;
  context.out_dir = folder;  // a relative save_policy lands in the output folder
  const experiments::RunResult a = kind->run(context);
  ASSERT_EQ(a.curves.size(), 2u);
  EXPECT_EQ(a.curves[0].name, "score");
  EXPECT_EQ(a.curves[0].x, (std::vector<double>{0, 3, 6}));
  EXPECT_EQ(a.curves[1].name, "pois_observed");
  EXPECT_TRUE(a.metrics.count("final_score"));
  EXPECT_TRUE(a.metrics.count("final_pois_observed"));
  EXPECT_TRUE(a.metrics.count("convergence_episode"));
  // Run 0 saved a HELM policy the coordinator can load.
  const HelmPolicy policy = HelmPolicy::load(folder / "policies" / "policy_helm-D.json");
  EXPECT_EQ(policy.agent_count(), 3u);
  context.variant = "flat-G";
  context.run_index = 1;  // not run 0: nothing saved
  kind->run(context);
  EXPECT_FALSE(std::filesystem::exists(folder / "policies" / "policy_flat-G.json"));
  std::filesystem::remove_all(folder);
}

TEST(HelmExperiments, ExplicitPoisAndACalibratedSpeedAreRead) {
  const auto params = parse_helm_params(
      params_of("params:\n  width: 30\n  height: 30\n  poi_positions: [4, 4, 26, 26, 15, 3]\n"
                "  speed_by_heading: [0.6, 0.4, 0.5]\n"));
  ASSERT_EQ(params.spec.pois, 3u);
  const auto pois = make_abstract_pois(params.spec, 99);  // the layout seed does not matter
  ASSERT_EQ(pois.size(), 3u);
  EXPECT_EQ(pois[2].position.x, 15.0);
  EXPECT_EQ(pois[2].position.y, 3.0);
  EXPECT_EQ(params.spec.speed_by_heading, (std::vector<double>{0.6, 0.4, 0.5}));
  // A robot heading +x in that domain rolls 0.6 m per step.
  AbstractPoiDomain domain(params.spec, pois);
  domain.reset({sim::abstract::AbstractRobot{10, 10, 0.0},
                sim::abstract::AbstractRobot{20, 20, 0.0}, sim::abstract::AbstractRobot{5, 20, 0.0},
                sim::abstract::AbstractRobot{20, 5, 0.0}});
  for (std::size_t i = 0; i < 4; ++i) domain.act(i, kStraight);
  domain.step();
  EXPECT_NEAR(domain.robots()[0].x_m, 10.6, 1e-12);
  for (const char* bad :
       {"params:\n  poi_positions: [1, 2, 3]\n", "params:\n  width: 10\n  poi_positions: [11, 2]\n",
        "params:\n  layout: corners\n  poi_positions: [1, 2]\n",
        "params:\n  speed_by_heading: [0.5]\n", "params:\n  speed_by_heading: [0.5, -1]\n"}) {
    EXPECT_THROW(parse_helm_params(params_of(bad)), sim::config::ConfigError) << bad;
  }
}

TEST(HelmExperiments, BadParamsNameTheField) {
  EXPECT_THROW(parse_helm_params(params_of("params:\n  robots: 0\n")), sim::config::ConfigError);
  EXPECT_THROW(parse_helm_params(params_of("params:\n  layout: spiral\n")),
               sim::config::ConfigError);
  EXPECT_THROW(parse_helm_params(params_of("params:\n  variants: [helm-X]\n")),
               sim::config::ConfigError);
  EXPECT_THROW(parse_helm_params(params_of("params:\n  gama: 0.9\n")), sim::config::ConfigError);
  try {
    parse_helm_params(params_of("params:\n  robots: 2\n  alpha: 1.5\n"));
    FAIL();
  } catch (const sim::config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("alpha"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("test.yaml:3"), std::string::npos) << e.what();
  }
  const auto defaults = parse_helm_params(params_of("params: {}\n"));
  EXPECT_EQ(defaults.variants.size(), 6u);
  EXPECT_EQ(defaults.spec.steps, 300);
}

TEST(HelmExperiments, ShippedExperimentFilesParse) {
  const std::filesystem::path root = std::filesystem::path(ICOSA_SOURCE_DIR) / "config/experiments";
  int files = 0;
  for (const char* name :
       {"table6_2/corners_4x4.yaml", "table6_2/one_corner_4x4.yaml", "table6_2/uniform_12x12.yaml",
        "table6_2/concentrated_24x24.yaml", "quick/rolling_corners_4x4.yaml"}) {
    const auto file = sim::config::YamlField::load_file(root / name);
    EXPECT_EQ(file.child("kind").as<std::string>(), "abstract_poi") << name;
    const auto params = parse_helm_params(file.child("params"));
    EXPECT_EQ(params.spec.steps, 300) << name;
    ++files;
  }
  EXPECT_EQ(files, 5);
  const auto big = parse_helm_params(
      sim::config::YamlField::load_file(root / "table6_2/concentrated_24x24.yaml").child("params"));
  EXPECT_EQ(big.spec.robots, 24u);
  EXPECT_EQ(big.variants.size(), 6u);
  ASSERT_TRUE(big.learning.helm_alpha.has_value());
}

TEST(HelmExperiments, PolicyPathTakesTheVariant) {
  EXPECT_EQ(policy_path_for("out/p_{variant}.json", "helm-D"), "out/p_helm-D.json");
  EXPECT_EQ(policy_path_for("out/p.json", "flat-L"), "out/p_flat-L.json");
}

TEST(HelmExperiments, MisspeltKeyIsRefusedNamingIt) {
  try {
    parse_helm_params(params_of("params:\n  robots: 4\n  gama: 0.9\n"));
    FAIL() << "gama accepted";
  } catch (const sim::config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("test.yaml:3:3: field 'params.gama': unknown parameter "
                                         "(did you mean 'gamma'?"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace icosa::coordination::helm
