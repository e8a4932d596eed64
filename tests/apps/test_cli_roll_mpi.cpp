// `mpirun -np N icosa learn roll`: rank 0 coordinates, the others score episodes, and the run
// is the one local threads give, to the last digit (real Open MPI, real Simbody).
#include <gtest/gtest.h>

#include <filesystem>

#include "tests/apps/cli_test_support.hpp"

namespace icosa::cli_testing {
namespace {

using icosa::testing::CommandResult;
using icosa::testing::read_text;

// The quick experiment with actuation noise, so that each episode's noise stream matters:
// a worker must give its share of a batch the streams the whole batch would give it.
std::string noisy_quick_roll(const std::filesystem::path& dir) {
  std::string text =
      read_text(std::string(ICOSA_SOURCE_DIR) + "/config/experiments/quick/openloop_roll.yaml");
  text += "actuation_noise_percent: 20\n";
  return write_file(dir / "noisy_quick.yaml", text);
}

CommandResult mpirun_roll(int ranks, const std::string& file, const std::filesystem::path& out) {
  // As root (CI) Open MPI wants both switches; --oversubscribe: more ranks than 2 cores.
  return icosa::testing::run_command(
      {ICOSA_MPIEXEC, "--allow-run-as-root", "--oversubscribe", "-np", std::to_string(ranks),
       icosa_path(), "learn", "roll", file, "--out", out.string()},
      std::chrono::seconds(120));
}

TEST(CliRollMpi, AnyRankCountGivesTheCurveOfLocalThreads) {
  TemporaryDirectory dir;
  const std::string file = noisy_quick_roll(dir.path());
  const CommandResult threads =
      run_icosa({"learn", "roll", file, "--out", (dir.path() / "threads").string()});
  ASSERT_EQ(threads.exit_code, 0) << describe(threads);
  const std::string curve = read_text(dir.path() / "threads" / "curve.csv");
  const std::string policy = read_text(dir.path() / "threads" / "best_policy.yaml");
  ASSERT_FALSE(curve.empty());
  for (const int ranks : {3, 2, 1}) {
    const auto out = dir.path() / ("mpi" + std::to_string(ranks));
    const CommandResult mpi = mpirun_roll(ranks, file, out);
    ASSERT_EQ(mpi.exit_code, 0) << ranks << " ranks: " << describe(mpi);
    EXPECT_TRUE(contains(mpi.err, std::to_string(ranks) + " MPI ranks")) << mpi.err;
    EXPECT_EQ(read_text(out / "curve.csv"), curve) << ranks << " ranks";
    EXPECT_EQ(read_text(out / "best_policy.yaml"), policy) << ranks << " ranks";
  }
}

// Flop and roll's episodes (each with its own goal direction) split over ranks the same way.
TEST(CliRollMpi, FlopAndRollGivesTheCurveOfLocalThreadsToo) {
  TemporaryDirectory dir;
  const std::string file = write_file(
      dir.path() / "flop_quick.yaml",
      "kind: flop_roll\nmodel: superball-openloop\nepisode_s: 4\nteams_per_generation: 8\n"
      "population_size: 4\nreplaced: 2\nepisodes: 16\nseed: 5\nactuation_noise_percent: 20\n"
      "threads: 2\n");
  const CommandResult threads =
      run_icosa({"learn", "roll", file, "--out", (dir.path() / "threads").string()});
  ASSERT_EQ(threads.exit_code, 0) << describe(threads);
  const std::string curve = read_text(dir.path() / "threads" / "curve.csv");
  ASSERT_FALSE(curve.empty());
  const auto out = dir.path() / "mpi3";
  const CommandResult mpi = mpirun_roll(3, file, out);
  ASSERT_EQ(mpi.exit_code, 0) << describe(mpi);
  EXPECT_EQ(read_text(out / "curve.csv"), curve);
  EXPECT_EQ(read_text(out / "best_policy.yaml"),
            read_text(dir.path() / "threads" / "best_policy.yaml"));
  EXPECT_TRUE(contains(read_text(out / "best_policy.yaml"), "kind: flop_roll"));
}

}  // namespace
}  // namespace icosa::cli_testing
