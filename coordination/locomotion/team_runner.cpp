#include "coordination/locomotion/team_runner.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace icosa::coordination::locomotion {

std::vector<TeamOutcome> score_in_batches(
    const TeamGenomes& genomes, std::size_t batch,
    const std::function<std::vector<TeamOutcome>(const TeamGenomes&)>& score_batch) {
  std::vector<TeamOutcome> out;
  for (std::size_t first = 0; first < genomes.size(); first += batch) {
    const std::size_t count = std::min(batch, genomes.size() - first);
    const TeamGenomes part(genomes.begin() + static_cast<std::ptrdiff_t>(first),
                           genomes.begin() + static_cast<std::ptrdiff_t>(first + count));
    const auto outcomes = score_batch(part);
    out.insert(out.end(), outcomes.begin(), outcomes.end());
  }
  return out;
}

std::vector<TeamOutcome> BatchScorer::score(const TeamGenomes& genomes) {
  return score_in_batches(genomes, batch(),
                          [this](const TeamGenomes& part) { return score_robots(part, 0); });
}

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

}  // namespace icosa::coordination::locomotion
