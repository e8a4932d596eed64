#pragma once

// A small worker pool for independent jobs (experiment runs, locomotion trials): `workers`
// threads each take the next index until none is left. Jobs write their own results (by
// index); the pool only hands out indices, stops on request or after a failure, and rethrows.

#include <cstddef>
#include <functional>
#include <stdexcept>
#include <string>

namespace icosa::coordination::experiments {

// Threads for `jobs` jobs when `requested` are asked for (0 or less: one per core): at least
// 1, at most one per job.
int worker_count(int requested, std::size_t jobs);

// What parallel_for rethrows: the first job that threw, and its exception.
struct JobFailure {
  std::size_t index = 0;
  std::exception_ptr error;
};

// Runs job(i) for i = 0 .. jobs - 1 on worker_count(workers, jobs) new threads and waits for
// them. No job starts once `stop` (optional) returns true or a job has thrown; the jobs
// running then finish. Returns the number of jobs that finished without throwing; when one
// threw, `failure` (if given) receives the first such job and the exception is not
// rethrown, otherwise it is rethrown after every thread has joined.
std::size_t parallel_for(std::size_t jobs, int workers, const std::function<void(std::size_t)>& job,
                         const std::function<bool()>& stop = {}, JobFailure* failure = nullptr);

}  // namespace icosa::coordination::experiments
