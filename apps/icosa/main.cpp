// icosa: one command line for running and inspecting icosa systems.
#include <CLI/CLI.hpp>

#include "apps/icosa/bag_commands.hpp"
#include "apps/icosa/cli_common.hpp"
#include "apps/icosa/learn_command.hpp"
#include "apps/icosa/log_command.hpp"
#include "apps/icosa/node_command.hpp"
#include "apps/icosa/policy_command.hpp"
#include "apps/icosa/ris_command.hpp"
#include "apps/icosa/run_command.hpp"
#include "apps/icosa/security_command.hpp"
#include "apps/icosa/sim_command.hpp"
#include "apps/icosa/topic_commands.hpp"
#include "apps/icosa/view_command.hpp"
#include "components/runtime/termination_signal.hpp"

int main(int argc, char** argv) {
  // Before any thread starts: SIGINT/SIGTERM then reach only our waits, so
  // every command shuts down cleanly (no shared-memory files left behind).
  icosa::runtime::block_termination_signals();

  CLI::App app{"icosa: middleware and simulator for teams of rolling tensegrity robots", "icosa"};
  app.require_subcommand(0, 1);  // parse_and_run names a missing one
  icosa::cli::add_run_command(app);
  icosa::cli::add_components_command(app);
  icosa::cli::add_sim_command(app);
  icosa::cli::add_ris_command(app);
  icosa::cli::add_learn_command(app);
  icosa::cli::add_policy_command(app);
  icosa::cli::add_topic_commands(app);
  icosa::cli::add_node_commands(app);
  icosa::cli::add_log_command(app);
  icosa::cli::add_security_commands(app);
  icosa::cli::add_record_command(app);
  icosa::cli::add_play_command(app);
  icosa::cli::add_bag_commands(app);
  icosa::cli::add_view_command(app);
  return icosa::cli::parse_and_run(app, argc, argv);
}
