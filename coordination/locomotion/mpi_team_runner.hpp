#pragma once

#include <memory>

#include "coordination/locomotion/team_runner.hpp"

// The MPI backend (Open MPI): `mpirun -np N icosa learn roll FILE` runs the learner on rank
// 0, which only coordinates, and scores every batch of teams on ranks 1..N-1, each batch
// split into contiguous shares, one per worker. A worker scores its share as the same robots
// of the same batch (sim::world::WorldSpec::noise_stream_offset), and every robot of a batch moves
// exactly as it would alone, so any rank count gives the curve that local threads give.
// Scheduling is mpirun's (or the cluster scheduler's); nothing here places processes.
namespace icosa::coordination::locomotion {

// Whether this process was started by an MPI launcher (mpirun, srun with PMIx): only then
// is MPI initialised, so a plain `icosa learn roll` never touches MPI.
bool launched_by_mpi();

// MPI_Init on construction, MPI_Finalize on destruction (one per process).
class MpiSession {
 public:
  MpiSession();
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  // Ends every rank of the job (after a worker failed: the coordinator would wait for ever).
  [[noreturn]] static void abort(const char* message);

 private:
  int rank_ = 0, size_ = 1;
};

// Rank 0's side. With no worker ranks (-np 1) it scores with `local` itself.
class MpiTeamRunner final : public TeamRunner {
 public:
  // `local` must be set up as the workers' scorers are (its batch decides how teams are
  // split).
  MpiTeamRunner(const MpiSession& session, std::unique_ptr<BatchScorer> local);
  ~MpiTeamRunner() override;  // tells the workers to stop

  int workers() const { return workers_; }

 protected:
  std::vector<TeamOutcome> score(const TeamGenomes& genomes) override;

 private:
  std::vector<TeamOutcome> score_batch(const TeamGenomes& batch);

  int workers_ = 0;
  std::size_t batch_ = 1;
  std::unique_ptr<BatchScorer> local_;
};

// A worker rank's loop: scores the shares rank 0 sends until it says stop.
void serve_teams(BatchScorer& scorer);

}  // namespace icosa::coordination::locomotion
