#include "coordination/coevolution/coevolution.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>
#include <stdexcept>

#include "sim/config/enum_names.hpp"

namespace icosa::coordination::coevolution {
namespace {

constexpr double kUnscored = -std::numeric_limits<double>::infinity();  // Algorithm 3's MIN

constexpr sim::config::EnumNames<FitnessAssignment, 4> kAssignmentNames{
    "fitness assignment",
    {{FitnessAssignment::historical_average, "historical_average"},
     {FitnessAssignment::standard, "standard"},
     {FitnessAssignment::lenient, "lenient"},
     {FitnessAssignment::hall_of_fame, "hall_of_fame"}}};

double mean_of(const std::vector<double>& v) {
  return v.empty() ? kUnscored : std::accumulate(v.begin(), v.end(), 0.0) / v.size();
}

}  // namespace

FitnessAssignment fitness_assignment_from(const std::string& name) {
  return kAssignmentNames.parse(name);
}

std::string to_string(FitnessAssignment assignment) {
  return std::string(kAssignmentNames.name_of(assignment));
}

void validate(const CoevolutionSpec& spec) {
  auto fail = [](const std::string& what) { throw std::invalid_argument("coevolution: " + what); };
  if (spec.agents == 0) fail("agents must be at least 1");
  if (spec.population_size < 2) fail("population_size must be at least 2");
  if (spec.teams_per_generation == 0) fail("teams_per_generation must be at least 1");
  if (spec.replaced == 0 || spec.replaced > spec.population_size / 2) {
    fail("replaced (k) must lie in 1..population_size/2, got " + std::to_string(spec.replaced));
  }
  if (spec.genes == 0) fail("genes must be at least 1");
  if (!(spec.gene_min < spec.gene_max)) fail("gene_min must be below gene_max");
  if (!(spec.mutation.gene_rate > 0.0 && spec.mutation.gene_rate <= 1.0)) {
    fail("mutation.gene_rate must lie in (0, 1]");
  }
  if (!(spec.mutation.step > 0.0 && spec.mutation.step <= 1.0)) {
    fail("mutation.step must lie in (0, 1]");
  }
}

Coevolution::Coevolution(CoevolutionSpec spec) : spec_(std::move(spec)), rng_(spec_.seed) {
  validate(spec_);
  populations_.resize(spec_.agents);
  for (auto& population : populations_) {
    population.resize(spec_.population_size);
    for (Member& member : population) {
      member.genome.resize(spec_.genes);
      for (double& gene : member.genome) {
        gene = spec_.gene_min + uniform01() * (spec_.gene_max - spec_.gene_min);
      }
      member.fitness = kUnscored;
    }
  }
}

// The generator's raw bits, not std:: distributions: those differ between standard
// libraries, and the same seed must give the same run everywhere.
double Coevolution::uniform01() { return static_cast<double>(rng_() >> 11) * 0x1.0p-53; }

std::size_t Coevolution::below(std::size_t n) {
  return static_cast<std::size_t>(uniform01() * static_cast<double>(n)) % n;
}

GenerationResult Coevolution::step(const TeamEvaluator& evaluate) {
  GenerationResult result;
  result.generation = ++generation_;
  // Random sampling: one random member of each population per team.
  std::vector<Team> teams(spec_.teams_per_generation, Team(spec_.agents));
  std::vector<std::vector<const Genome*>> genomes(teams.size());
  for (std::size_t t = 0; t < teams.size(); ++t) {
    for (std::size_t a = 0; a < spec_.agents; ++a) {
      teams[t][a] = below(spec_.population_size);
      genomes[t].push_back(&populations_[a][teams[t][a]].genome);
    }
  }
  const std::vector<double> scores = evaluate(genomes);
  if (scores.size() != teams.size()) {
    throw std::logic_error("coevolution: the evaluator returned " + std::to_string(scores.size()) +
                           " scores for " + std::to_string(teams.size()) + " teams");
  }
  std::size_t evaluations = teams.size();
  const auto best =
      static_cast<std::size_t>(std::max_element(scores.begin(), scores.end()) - scores.begin());
  result.best_score = scores[best];
  result.mean_score = std::accumulate(scores.begin(), scores.end(), 0.0) / scores.size();
  result.best_team = teams[best];
  for (const Genome* g : genomes[best]) result.best_genomes.push_back(*g);
  if (scores[best] > best_score_) {
    best_score_ = scores[best];
    best_genomes_ = result.best_genomes;
  }
  assign_fitness(teams, scores, evaluate, evaluations);
  select_and_mutate();
  evaluations_ += evaluations;
  result.evaluations = evaluations;
  result.best_so_far = best_score_;
  return result;
}

void Coevolution::assign_fitness(const std::vector<Team>& teams, const std::vector<double>& scores,
                                 const TeamEvaluator& evaluate, std::size_t& evaluations) {
  const FitnessAssignment assignment = spec_.assignment;
  // This generation's credits, per member.
  std::vector<std::vector<std::vector<double>>> credits(
      spec_.agents, std::vector<std::vector<double>>(spec_.population_size));
  for (std::size_t t = 0; t < teams.size(); ++t) {
    for (std::size_t a = 0; a < spec_.agents; ++a) credits[a][teams[t][a]].push_back(scores[t]);
  }
  if (assignment == FitnessAssignment::hall_of_fame) {
    // Every member tried in the best team so far, in its agent's place.
    std::vector<std::vector<const Genome*>> trials;
    for (std::size_t a = 0; a < spec_.agents; ++a) {
      for (std::size_t m = 0; m < spec_.population_size; ++m) {
        std::vector<const Genome*> team;
        for (std::size_t b = 0; b < spec_.agents; ++b) {
          team.push_back(b == a ? &populations_[a][m].genome : &best_genomes_[b]);
        }
        trials.push_back(std::move(team));
      }
    }
    const std::vector<double> trial_scores = evaluate(trials);
    evaluations += trials.size();
    for (std::size_t a = 0, i = 0; a < spec_.agents; ++a) {
      for (std::size_t m = 0; m < spec_.population_size; ++m, ++i) {
        populations_[a][m].history = {trial_scores[i]};
        populations_[a][m].fitness = trial_scores[i];
      }
    }
    return;
  }
  for (std::size_t a = 0; a < spec_.agents; ++a) {
    for (std::size_t m = 0; m < spec_.population_size; ++m) {
      Member& member = populations_[a][m];
      const std::vector<double>& mine = credits[a][m];
      switch (assignment) {
        case FitnessAssignment::historical_average:
          member.history.insert(member.history.end(), mine.begin(), mine.end());
          member.fitness = mean_of(member.history);
          break;
        case FitnessAssignment::standard:
          member.history = mine;
          member.fitness = mean_of(mine);
          break;
        case FitnessAssignment::lenient:
          member.history = mine;
          member.fitness = mine.empty() ? kUnscored : *std::max_element(mine.begin(), mine.end());
          break;
        case FitnessAssignment::hall_of_fame:
          break;
      }
    }
  }
}

nlohmann::json Coevolution::save() const {
  nlohmann::json populations = nlohmann::json::array();
  for (const auto& population : populations_) {
    nlohmann::json members = nlohmann::json::array();
    for (const Member& m : population) {
      // Infinite fitness (MIN) is not JSON: stored as null.
      members.push_back(
          {{"genome", m.genome},
           {"history", m.history},
           {"fitness", std::isfinite(m.fitness) ? nlohmann::json(m.fitness) : nlohmann::json()}});
    }
    populations.push_back(std::move(members));
  }
  std::ostringstream rng;
  rng << rng_;
  return {{"generation", generation_}, {"evaluations", evaluations_},
          {"best_score", best_score_}, {"best_genomes", best_genomes_},
          {"rng", rng.str()},          {"populations", std::move(populations)}};
}

Coevolution Coevolution::restore(CoevolutionSpec spec, const nlohmann::json& state) {
  Coevolution out(std::move(spec));
  out.generation_ = state.at("generation").get<std::size_t>();
  out.evaluations_ = state.at("evaluations").get<std::size_t>();
  out.best_score_ = state.at("best_score").get<double>();
  out.best_genomes_ = state.at("best_genomes").get<std::vector<Genome>>();
  std::istringstream rng(state.at("rng").get<std::string>());
  rng >> out.rng_;
  const auto& populations = state.at("populations");
  if (populations.size() != out.populations_.size()) {
    throw std::invalid_argument("coevolution checkpoint: " + std::to_string(populations.size()) +
                                " populations for " + std::to_string(out.populations_.size()) +
                                " agents");
  }
  for (std::size_t a = 0; a < populations.size(); ++a) {
    if (populations[a].size() != out.populations_[a].size()) {
      throw std::invalid_argument("coevolution checkpoint: population sizes differ");
    }
    for (std::size_t i = 0; i < populations[a].size(); ++i) {
      const auto& m = populations[a][i];
      Member& member = out.populations_[a][i];
      member.genome = m.at("genome").get<Genome>();
      member.history = m.at("history").get<std::vector<double>>();
      member.fitness = m.at("fitness").is_null() ? kUnscored : m.at("fitness").get<double>();
    }
  }
  return out;
}

void Coevolution::select_and_mutate() {
  const std::size_t k = spec_.replaced;
  const double span = spec_.gene_max - spec_.gene_min;
  for (auto& population : populations_) {
    // Order the population (best first; ties keep their order, so runs are reproducible).
    std::stable_sort(population.begin(), population.end(),
                     [](const Member& a, const Member& b) { return a.fitness > b.fitness; });
    const std::size_t size = population.size();
    for (std::size_t i = 0; i < k; ++i) {
      // Eliminate the last k; copy the first k there; score MIN; mutate; empty history.
      Member& child = population[size - k + i];
      child.genome = population[i].genome;
      child.history.clear();
      child.fitness = kUnscored;
      for (double& gene : child.genome) {
        if (uniform01() >= spec_.mutation.gene_rate) continue;
        const double move = (2.0 * uniform01() - 1.0) * spec_.mutation.step * span;
        gene = std::clamp(gene + move, spec_.gene_min, spec_.gene_max);
      }
    }
  }
}

}  // namespace icosa::coordination::coevolution
