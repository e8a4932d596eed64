#pragma once

#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

// Cooperative coevolution (dissertation chapter 3): one population per agent; each generation
// forms random teams (one member of each population), evaluates each team once and credits
// its score to every member; a pluggable fitness assignment turns those credits into each
// member's fitness; then every population keeps its best, drops its worst k and refills them
// with mutated copies of its best k. Plain C++: no robot, no simulator, no DDS. The learners of
// coordination/locomotion evaluate teams on the Simbody world; tests use synthetic problems.
namespace icosa::coordination::coevolution {

using Genome = std::vector<double>;

enum class FitnessAssignment {
  // Algorithm 3: each member keeps the scores of every team it was in, for as long as it
  // survives unchanged; its fitness is their mean. New and mutated members start empty.
  historical_average,
  standard,      // the mean of this generation's scores
  lenient,       // the best of this generation's scores (optimistic credit assignment)
  hall_of_fame,  // the score of the best team so far with this member in its place
};
FitnessAssignment fitness_assignment_from(const std::string& name);  // throws on unknown
std::string to_string(FitnessAssignment assignment);

// Mutation of a copy: every gene moves, with probability `gene_rate`, by a uniform draw in
// [-step, +step] x (max - min), then is clamped to [min, max]. Bounded by construction.
struct MutationSpec {
  double gene_rate = 0.2;
  double step = 0.1;
};

struct CoevolutionSpec {
  std::size_t agents = 24;
  std::size_t population_size = 10;
  std::size_t teams_per_generation = 50;
  std::size_t replaced = 5;  // k: the worst k of each population give way to copies of the best k
  std::size_t genes = 5;     // genome length of every member
  double gene_min = 0.0;
  double gene_max = 1.0;
  MutationSpec mutation;
  FitnessAssignment assignment = FitnessAssignment::historical_average;
  std::uint64_t seed = 1;
};
// Throws std::invalid_argument naming the field for impossible specs.
void validate(const CoevolutionSpec& spec);

struct Member {
  Genome genome;
  std::vector<double> history;  // the scores credited to it (see FitnessAssignment)
  double fitness = 0.0;
};

// A team: for each agent, the index of its member in that agent's population.
using Team = std::vector<std::size_t>;

// Scores teams, in order: genomes[t][a] is agent a's genome in team t. Return one score per
// team (higher is better). Backends (threads, MPI) implement it; batches let them spread work.
using TeamEvaluator =
    std::function<std::vector<double>(const std::vector<std::vector<const Genome*>>& genomes)>;

struct GenerationResult {
  std::size_t generation = 0;        // 1 for the first
  std::size_t evaluations = 0;       // teams scored this generation (hall of fame adds its own)
  double best_score = 0.0;           // the best team score of this generation
  double mean_score = 0.0;           // the mean team score of this generation
  double best_so_far = 0.0;          // over every generation
  Team best_team;                    // this generation's best team (before selection)
  std::vector<Genome> best_genomes;  // its genomes
};

class Coevolution {
 public:
  explicit Coevolution(CoevolutionSpec spec);

  // One generation: random teams, evaluation, fitness, selection and mutation.
  GenerationResult step(const TeamEvaluator& evaluate);

  const CoevolutionSpec& spec() const { return spec_; }
  const std::vector<std::vector<Member>>& populations() const { return populations_; }
  std::size_t generation() const { return generation_; }
  std::size_t evaluations() const { return evaluations_; }
  // The best team scored so far and its genomes (empty before the first generation).
  double best_score() const { return best_score_; }
  const std::vector<Genome>& best_genomes() const { return best_genomes_; }

  // Everything that changes between generations (populations with their histories and
  // fitness, the generator's state, counters, the best team so far), for checkpoints:
  // restore(spec, save()) continues to the identical run.
  nlohmann::json save() const;
  static Coevolution restore(CoevolutionSpec spec, const nlohmann::json& state);

 private:
  double uniform01();
  std::size_t below(std::size_t n);
  void assign_fitness(const std::vector<Team>& teams, const std::vector<double>& scores,
                      const TeamEvaluator& evaluate, std::size_t& evaluations);
  void select_and_mutate();

  CoevolutionSpec spec_;
  std::mt19937_64 rng_;
  std::vector<std::vector<Member>> populations_;
  std::size_t generation_ = 0;
  std::size_t evaluations_ = 0;
  double best_score_ = -1e300;
  std::vector<Genome> best_genomes_;
};

}  // namespace icosa::coordination::coevolution
