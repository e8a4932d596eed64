#include "apps/cli/view_command.hpp"

#include <fmt/core.h>

#include <memory>
#include <string>

#include "apps/cli/cli_common.hpp"
#include "components/viewer/viewer_service.hpp"
#include "sim/config/config_error.hpp"

namespace icosa::apps::cli {
namespace {

struct ViewCommandOptions {
  components::viewer::ViewerOptions viewer;
  std::string bag;
  std::string web_root;
  double duration_s = 0.0;
  DomainOptions domain;
};

int view(ViewCommandOptions options) {
  if (!options.bag.empty()) options.viewer.bag = options.bag;
  options.viewer.server.web_root = options.web_root.empty()
                                       ? components::viewer::default_web_root()
                                       : std::filesystem::path(options.web_root);
  if (!std::filesystem::is_regular_file(options.viewer.server.web_root / "index.html")) {
    throw sim::config::ConfigError(options.viewer.server.web_root.string() +
                                   ": no viewer page (index.html) here; give --web-root");
  }
  if (!std::filesystem::is_regular_file(options.viewer.server.web_root /
                                        "node_modules/three/build/three.module.js")) {
    throw sim::config::ConfigError(
        options.viewer.server.web_root.string() +
        "/node_modules: three.js is missing; run scripts/setup.sh (npm ci)");
  }
  std::shared_ptr<components::runtime::Participant> participant;
  if (!options.viewer.bag) {
    participant =
        components::runtime::Participant::get_or_create(resolve_participant(options.domain));
  }
  components::viewer::ViewerService service(options.viewer, participant);
  const std::string host = options.viewer.server.host;
  fmt::print("view: http://{}:{}/ ({}; Foxglove / Lichtblick: ws://{}:{}); Ctrl-C stops\n", host,
             service.port(), options.viewer.bag ? "bag " + options.bag : "live from the domain",
             host, service.port());
  std::fflush(stdout);
  std::size_t clients = 0;
  run_until_stopped(options.duration_s, 1.0, [&](double) {
    if (service.clients() == clients) return;
    clients = service.clients();
    fmt::print(stderr, "view: {} client(s) connected\n", clients);
  });
  return kExitOk;
}

}  // namespace

void add_view_command(CLI::App& app) {
  auto [command, options] = add_command<ViewCommandOptions>(
      app, "view",
      "Serve the 3D viewer (robots, cables by tension, terrain, POIs, paths, score, plots) to a "
      "browser, live from the domain or from a bag; speaks the Foxglove WebSocket protocol",
      view);
  command
      ->add_option("--port", options->viewer.server.port,
                   "TCP port for HTTP and WebSocket (0: any free one, printed)")
      ->capture_default_str();
  command
      ->add_option("--host", options->viewer.server.host,
                   "Address to listen on (0.0.0.0: every interface)")
      ->capture_default_str();
  command->add_option("--bag", options->bag, "Show a bag (from `icosa record`) with a time slider");
  command->add_option("--web-root", options->web_root,
                      "The viewer page's folder (default: share/icosa/viewer)");
  command->add_option("--scene-rate", options->viewer.scene_rate_hz, "Scene updates per second")
      ->check(positive())
      ->capture_default_str();
  command->add_option("--duration", options->duration_s, "Stop after this many seconds")
      ->check(positive());
  add_domain_option(*command, options->domain);
}

}  // namespace icosa::apps::cli
