#include "apps/cli/run_command.hpp"

#include <fmt/core.h>

#include <memory>
#include <string>
#include <vector>

#include "apps/cli/cli_common.hpp"
#include "apps/cli/component_parameters_output.hpp"
#include "components/builtin_components.hpp"
#include "components/runtime/container.hpp"
#include "components/runtime/plugin_loader.hpp"
#include "components/runtime/termination_signal.hpp"
#include "sim/config/name_list.hpp"

namespace icosa::apps::cli {
namespace {

struct RunCommandOptions {
  std::string file;
  std::optional<double> duration_s;
  std::optional<std::string> state;
  DomainOptions domain;
};

components::runtime::ComponentRegistry builtin_registry() {
  components::runtime::ComponentRegistry registry;
  components::register_builtin_components(registry);
  return registry;
}

int run_container(const RunCommandOptions& options) {
  components::runtime::ContainerConfig config =
      components::runtime::load_container_config(options.file);
  config.participant = resolve_participant(options.domain, config.participant);
  if (options.state) config.state = *components::runtime::state_source_named(*options.state);
  components::runtime::ComponentRegistry registry = builtin_registry();
  components::runtime::load_plugins(config, registry);

  components::runtime::Container container(config, registry);
  const std::string partitions = sim::config::join_names(config.participant.partitions, ",", ",");
  fmt::print("icosa run: {} components from {} on domain {}{}, {} clock, {} state\n",
             config.components.size(), options.file, config.participant.domain_id,
             partitions.empty() ? "" : " partitions " + partitions,
             config.clock == components::runtime::ClockSource::sim ? "sim" : "wall",
             components::runtime::to_string(config.state));
  // Ctrl-C while thousands of components start is honoured between components.
  int start_signal = 0;
  const auto stop_requested = [&] {
    return (start_signal = components::runtime::poll_termination()) != 0;
  };
  try {
    container.configure(stop_requested);
    container.activate(stop_requested);
  } catch (const components::runtime::StartInterrupted&) {
    container.shutdown();
    fmt::print("signal received while starting; stopped cleanly\n");
    return kExitOk;
  }
  for (const auto& component : container.components()) {
    fmt::print("  {} ({}): {}\n", component->name(), component->type(),
               components::runtime::to_string(component->state()));
  }
  if (options.duration_s) {
    fmt::print("running for {} s (Ctrl-C stops earlier)\n", *options.duration_s);
  } else {
    fmt::print("running; Ctrl-C stops\n");
  }
  std::fflush(stdout);
  const int signal = components::runtime::wait_for_termination(options.duration_s);
  fmt::print("{}; shutting down\n", signal == components::runtime::kEndRequested
                                        ? "the world's duration ended"
                                    : signal != 0 ? "signal received"
                                                  : "duration reached");
  container.shutdown();
  fmt::print("stopped cleanly\n");
  return kExitOk;
}

}  // namespace

void add_run_command(CLI::App& app) {
  auto [command, options] = add_command<RunCommandOptions>(
      app, "run", "Host the components named in a container file until Ctrl-C (or --duration)",
      run_container);
  command->add_option("file", options->file, "container YAML file (see config/missions/)")
      ->required();
  command->add_option("--duration", options->duration_s, "stop after this many seconds")
      ->check(positive());
  command
      ->add_option("--state", options->state,
                   "what the state estimators publish on robot_state, whatever the file's "
                   "`state:` says: estimated (from the robots' sensors) or ground_truth")
      ->check(CLI::IsMember({"estimated", "ground_truth"}));
  add_domain_option(*command, options->domain);
}

void add_components_command(CLI::App& app) {
  struct ComponentsOptions {
    std::vector<std::string> plugins;
    std::string params_of;
    bool json = false;
  };
  auto options = std::make_shared<ComponentsOptions>();
  CLI::App* command =
      app.add_subcommand("components", "List the component types a container file can name");
  command->add_option("--plugin", options->plugins,
                      "also load this component plugin (a shared library; repeatable) and list "
                      "its types");
  command->add_option("--params", options->params_of,
                      "list the parameters of this component type instead (key, type, default, "
                      "range, required, description)");
  command->add_flag("--json", options->json, "with --params: as a JSON array");
  command->callback([options] {
    run_subcommand([&] {
      components::runtime::ComponentRegistry registry = builtin_registry();
      for (const auto& library : options->plugins) {
        components::runtime::load_component_plugin(library, registry);
      }
      if (!options->params_of.empty()) {
        print_component_parameters(registry, options->params_of, options->json);
        return kExitOk;
      }
      for (const auto& [type, entry] : registry.entries()) {
        const std::string origin = entry.origin == "built-in" ? "" : "  [" + entry.origin + "]";
        fmt::print("{:<18} {}{}\n", type, entry.description, origin);
      }
      return kExitOk;
    });
  });
}

}  // namespace icosa::apps::cli
