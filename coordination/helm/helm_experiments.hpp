#pragma once

// Registers the experiment kind "abstract_poi" (HELM and flat learners in the rolling-robot
// POI domain, section 6.2; config/experiments/table6_2/). Its `params:`
//   width, height      field size, metres (default 50 x 50)
//   robots, pois       team size and POI count (default 4, 4)
//   layout             corners | one_corner | uniform | concentrated (default corners)
//   beta               observation distance of eq. 6.1, metres (default 10)
//   speed              metres rolled per step (default 1)
//   turn_rad           the fixed turn of the left / right actions (default 0.5)
//   steps              steps per episode (default 300)
//   start_radius       robots start within this distance of the centre (default 5)
//   density_radius     HELM: other robots "around the POI" within this radius (default beta)
//   episodes           learning episodes per run (default 1500)
//   eval_every         a greedy evaluation episode every this many episodes (default 25)
//   final_evals        greedy episodes averaged into the final metrics (default 5)
//   alpha, gamma, epsilon, epsilon_final, initial_q   SARSA (defaults 0.1, 0.95, 0.1, 0.01, 0)
//   helm_alpha, flat_alpha   optional per-method alpha (default: alpha)
//   variants           list of helm-D, helm-G, helm-L, flat-D, flat-G, flat-L (default all)
//   figure             file stem prefix of the plots (default "rolling")
//   save_policy        optional path: run 0 of each variant saves its learned policy there,
//                      "{variant}" replaced by the variant name (inserted before the
//                      extension when absent); relative paths are taken from the working
//                      directory. HELM variants write HelmPolicy files, flat ones FlatPolicy.
// Curves "score" and "pois_observed" (x = learning episodes); metrics final_score,
// final_pois_observed, final_redundant_robots, convergence_episode.

#include <filesystem>
#include <string>

#include "coordination/helm/team_learning.hpp"
#include "sim/config/yaml_field.hpp"

namespace icosa::coordination::helm {

void register_helm_experiments();

// The spec and learning parameters of a `params:` map (ConfigError naming the field).
struct HelmExperimentParams {
  AbstractPoiSpec spec;
  TeamLearningParams learning;
  std::vector<std::string> variants;
  std::string figure = "rolling";
  std::string save_policy;
};
HelmExperimentParams parse_helm_params(const sim::config::YamlField& params);

// save_policy with the variant filled in.
std::filesystem::path policy_path_for(const std::string& save_policy, const std::string& variant);

}  // namespace icosa::coordination::helm
