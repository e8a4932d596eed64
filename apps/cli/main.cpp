// icosa: one command line for running and inspecting icosa systems.
#include <CLI/CLI.hpp>

#include "apps/cli/bag_commands.hpp"
#include "apps/cli/cli_common.hpp"
#include "apps/cli/learn_command.hpp"
#include "apps/cli/log_command.hpp"
#include "apps/cli/node_command.hpp"
#include "apps/cli/policy_command.hpp"
#include "apps/cli/ris_command.hpp"
#include "apps/cli/run_command.hpp"
#include "apps/cli/security_command.hpp"
#include "apps/cli/sense_command.hpp"
#include "apps/cli/sim_command.hpp"
#include "apps/cli/topic_commands.hpp"
#include "apps/cli/view_command.hpp"
#include "components/runtime/termination_signal.hpp"

int main(int argc, char** argv) {
  // Before any thread starts: SIGINT/SIGTERM then reach only our waits, so
  // every command shuts down cleanly (no shared-memory files left behind).
  icosa::components::runtime::block_termination_signals();

  CLI::App app{"icosa: middleware and simulator for teams of rolling tensegrity robots", "icosa"};
  app.require_subcommand(0, 1);  // parse_and_run names a missing one
  icosa::apps::cli::add_run_command(app);
  icosa::apps::cli::add_components_command(app);
  icosa::apps::cli::add_sim_command(app);
  icosa::apps::cli::add_ris_command(app);
  icosa::apps::cli::add_learn_command(app);
  icosa::apps::cli::add_policy_command(app);
  icosa::apps::cli::add_sense_command(app);
  icosa::apps::cli::add_topic_commands(app);
  icosa::apps::cli::add_node_commands(app);
  icosa::apps::cli::add_log_command(app);
  icosa::apps::cli::add_security_commands(app);
  icosa::apps::cli::add_record_command(app);
  icosa::apps::cli::add_play_command(app);
  icosa::apps::cli::add_bag_commands(app);
  icosa::apps::cli::add_view_command(app);
  return icosa::apps::cli::parse_and_run(app, argc, argv);
}
