#include "coordination/locomotion/team_runner.hpp"

#include <stdexcept>
#include <string>

namespace icosa::locomotion {

std::vector<TeamOutcome> TeamRunner::run(const TeamGenomes& genomes) {
  std::vector<TeamOutcome> out = score(genomes);
  if (out.size() != genomes.size()) {
    throw std::logic_error("team runner: " + std::to_string(out.size()) + " outcomes for " +
                           std::to_string(genomes.size()) + " teams");
  }
  for (const TeamOutcome& outcome : out) {
    ++episodes_;
    if (outcome.infeasible) ++infeasible_;
  }
  return out;
}

coevolution::TeamEvaluator TeamRunner::as_team_evaluator() {
  return [this](const TeamGenomes& genomes) {
    std::vector<double> scores;
    for (const TeamOutcome& o : run(genomes)) scores.push_back(o.score_m);
    return scores;
  };
}

std::pair<std::size_t, std::size_t> TeamRunner::take_counts() {
  const std::pair<std::size_t, std::size_t> since{episodes_ - counted_episodes_,
                                                  infeasible_ - counted_infeasible_};
  counted_episodes_ = episodes_;
  counted_infeasible_ = infeasible_;
  return since;
}

}  // namespace icosa::locomotion
