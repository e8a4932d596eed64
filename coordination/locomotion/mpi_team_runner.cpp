#include "coordination/locomotion/mpi_team_runner.hpp"

#include <mpi.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <thread>

namespace icosa::coordination::locomotion {
namespace {

constexpr int kCoordinator = 0;
constexpr int kWorkTag = 1;    // doubles: count, first stream, agents, genes, the genes
constexpr int kResultTag = 2;  // doubles: each team's outcome (kOutcomeDoubles of them)
constexpr int kStopTag = 3;    // empty

// A team's outcome as doubles, all of it: every backend gives the identical outcome.
constexpr std::size_t kOutcomeDoubles = 8;

void append_outcome(const TeamOutcome& o, std::vector<double>& reply) {
  reply.insert(reply.end(), {o.score_m, o.distance_m, o.infeasible ? 1.0 : 0.0, o.infeasible_time_s,
                             o.end_time_s, o.start_distance_to_goal_m, o.end_distance_to_goal_m,
                             o.distance_toward_goal_m});
}

TeamOutcome outcome_at(const double* d) {
  return TeamOutcome{d[0], d[1], d[2] != 0.0, d[3], d[4], d[5], d[6], d[7]};
}

void check(int code, const char* what) {
  if (code != MPI_SUCCESS) throw std::runtime_error(std::string("MPI: ") + what + " failed");
}

// Waits for the receives without spinning a core: Open MPI's blocking calls busy-poll, and
// the coordinator would otherwise take a core from the workers for the whole run.
void wait_politely(std::vector<MPI_Request>& requests) {
  for (;;) {
    int done = 0;
    check(
        MPI_Testall(static_cast<int>(requests.size()), requests.data(), &done, MPI_STATUSES_IGNORE),
        "MPI_Testall");
    if (done) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
}

std::vector<double> pack(const TeamGenomes& teams, std::size_t first, std::size_t count,
                         std::size_t first_stream) {
  const std::size_t agents = teams.empty() ? 0 : teams[first].size();
  const std::size_t genes = agents == 0 ? 0 : teams[first][0]->size();
  std::vector<double> message{static_cast<double>(count), static_cast<double>(first_stream),
                              static_cast<double>(agents), static_cast<double>(genes)};
  message.reserve(4 + count * agents * genes);
  for (std::size_t t = first; t < first + count; ++t) {
    for (const coevolution::Genome* genome : teams[t]) {
      if (genome->size() != genes) throw std::invalid_argument("MPI: genomes of unequal length");
      message.insert(message.end(), genome->begin(), genome->end());
    }
  }
  return message;
}

}  // namespace

bool launched_by_mpi() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK"}) {
    if (std::getenv(name)) return true;
  }
  return false;
}

MpiSession::MpiSession() {
  check(MPI_Init(nullptr, nullptr), "MPI_Init");
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiSession::~MpiSession() { MPI_Finalize(); }

void MpiSession::abort(const char* message) {
  std::fprintf(stderr, "icosa: %s\n", message);
  MPI_Abort(MPI_COMM_WORLD, 1);
  std::abort();  // MPI_Abort does not return; this keeps [[noreturn]] honest
}

MpiTeamRunner::MpiTeamRunner(const MpiSession& session, std::unique_ptr<BatchScorer> local)
    : workers_(session.size() - 1), batch_(local->batch()), local_(std::move(local)) {}

MpiTeamRunner::~MpiTeamRunner() {
  for (int worker = 1; worker <= workers_; ++worker) {
    MPI_Send(nullptr, 0, MPI_DOUBLE, worker, kStopTag, MPI_COMM_WORLD);
  }
}

std::vector<TeamOutcome> MpiTeamRunner::score(const TeamGenomes& genomes) {
  return score_in_batches(genomes, batch_, [this](const TeamGenomes& batch) {
    return workers_ == 0 ? local_->score_robots(batch, 0) : score_batch(batch);
  });
}

std::vector<TeamOutcome> MpiTeamRunner::score_batch(const TeamGenomes& batch) {
  // Contiguous shares as equal as possible; the first ones take one more.
  const std::size_t workers = static_cast<std::size_t>(workers_);
  std::vector<std::size_t> first(workers + 1, 0);
  for (std::size_t w = 0; w < workers; ++w) {
    first[w + 1] = first[w] + batch.size() / workers + (w < batch.size() % workers ? 1 : 0);
  }
  std::vector<std::vector<double>> sent(workers), received(workers);
  std::vector<MPI_Request> requests;
  for (std::size_t w = 0; w < workers; ++w) {
    const std::size_t count = first[w + 1] - first[w];
    if (count == 0) continue;
    const int rank = static_cast<int>(w) + 1;
    sent[w] = pack(batch, first[w], count, first[w]);
    received[w].resize(kOutcomeDoubles * count);
    requests.emplace_back();
    check(MPI_Isend(sent[w].data(), static_cast<int>(sent[w].size()), MPI_DOUBLE, rank, kWorkTag,
                    MPI_COMM_WORLD, &requests.back()),
          "MPI_Isend");
    requests.emplace_back();
    check(MPI_Irecv(received[w].data(), static_cast<int>(received[w].size()), MPI_DOUBLE, rank,
                    kResultTag, MPI_COMM_WORLD, &requests.back()),
          "MPI_Irecv");
  }
  wait_politely(requests);
  std::vector<TeamOutcome> out;
  for (std::size_t w = 0; w < workers; ++w) {
    for (std::size_t i = 0; i + kOutcomeDoubles <= received[w].size(); i += kOutcomeDoubles) {
      out.push_back(outcome_at(&received[w][i]));
    }
  }
  return out;
}

void serve_teams(BatchScorer& scorer) {
  for (;;) {
    MPI_Status status;
    check(MPI_Probe(kCoordinator, MPI_ANY_TAG, MPI_COMM_WORLD, &status), "MPI_Probe");
    int size = 0;
    MPI_Get_count(&status, MPI_DOUBLE, &size);
    std::vector<double> message(static_cast<std::size_t>(size));
    check(MPI_Recv(message.data(), size, MPI_DOUBLE, kCoordinator, status.MPI_TAG, MPI_COMM_WORLD,
                   MPI_STATUS_IGNORE),
          "MPI_Recv");
    if (status.MPI_TAG == kStopTag) return;
    const auto count = static_cast<std::size_t>(message.at(0));
    const auto first_stream = static_cast<std::size_t>(message.at(1));
    const auto agents = static_cast<std::size_t>(message.at(2));
    const auto genes = static_cast<std::size_t>(message.at(3));
    if (message.size() != 4 + count * agents * genes) {
      MpiSession::abort("MPI worker: a malformed message from the coordinator");
    }
    std::vector<std::vector<coevolution::Genome>> teams(count);
    TeamGenomes pointers(count);
    for (std::size_t t = 0; t < count; ++t) {
      for (std::size_t a = 0; a < agents; ++a) {
        const auto begin =
            message.begin() + static_cast<std::ptrdiff_t>(4 + (t * agents + a) * genes);
        teams[t].emplace_back(begin, begin + static_cast<std::ptrdiff_t>(genes));
      }
      for (const auto& genome : teams[t]) pointers[t].push_back(&genome);
    }
    std::vector<double> reply;
    try {
      for (const TeamOutcome& o : scorer.score_robots(pointers, first_stream)) {
        append_outcome(o, reply);
      }
    } catch (const std::exception& error) {
      MpiSession::abort((std::string("MPI worker: ") + error.what()).c_str());
    }
    check(MPI_Send(reply.data(), static_cast<int>(reply.size()), MPI_DOUBLE, kCoordinator,
                   kResultTag, MPI_COMM_WORLD),
          "MPI_Send");
  }
}

}  // namespace icosa::coordination::locomotion
