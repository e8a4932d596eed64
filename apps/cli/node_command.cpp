#include "apps/cli/node_command.hpp"

#include <fmt/core.h>

#include <memory>
#include <nlohmann/json.hpp>

#include "apps/cli/cli_common.hpp"
#include "apps/cli/listing_output.hpp"
#include "components/introspection/node_listing.hpp"

namespace icosa::apps::cli {
namespace {

struct NodeListOptions {
  double wait_s = 1.5;
  bool json = false;
  DomainOptions domain;
};

int list_nodes(const NodeListOptions& options) {
  auto participant =
      components::runtime::Participant::get_or_create(resolve_participant(options.domain));
  const auto records = components::introspection::list_components(
      *participant, std::chrono::milliseconds(static_cast<long>(options.wait_s * 1000)));
  if (options.json) {
    print_json_array(records, [](const auto& r) {
      return nlohmann::ordered_json{{"node", r.node},   {"process", r.process_name},
                                    {"pid", r.pid},     {"component", r.component},
                                    {"type", r.type},   {"state", r.state},
                                    {"level", r.level}, {"message", r.message}};
    });
    return kExitOk;
  }
  if (records.empty()) {
    print_nothing_seen("components", participant->config().domain_id, options.wait_s);
    return kExitOk;
  }
  std::string current_node;
  for (const auto& r : records) {
    if (r.node != current_node) {
      current_node = r.node;
      fmt::print("{} ({}, pid {})\n", r.node, r.process_name, r.pid);
    }
    fmt::print("  {:<20} {:<18} {}", r.component, r.type, r.state);
    if (r.level != "ok" || !r.message.empty()) fmt::print("  {}: {}", r.level, r.message);
    fmt::print("\n");
  }
  return kExitOk;
}

}  // namespace

void add_node_commands(CLI::App& app) {
  CLI::App* node = app.add_subcommand("node", "Inspect the processes hosting components");
  node->require_subcommand(0, 1);  // parse_and_run names a missing one
  auto [list, options] = add_command<NodeListOptions>(
      *node, "list", "List processes, their components and lifecycle states", list_nodes);
  list->add_option("--wait", options->wait_s,
                   "seconds to collect announcements at least (longer while writers found "
                   "late are still delivering, up to 5 s more)")
      ->check(CLI::Range(0.0, 3600.0))
      ->capture_default_str();
  list->add_flag("--json", options->json, "print JSON");
  add_domain_option(*list, options->domain);
}

}  // namespace icosa::apps::cli
