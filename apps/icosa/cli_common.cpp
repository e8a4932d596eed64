#include "apps/icosa/cli_common.hpp"

#include <fmt/core.h>

#include "components/runtime/component_registry.hpp"
#include "components/runtime/config_error.hpp"
#include "components/runtime/termination_signal.hpp"

namespace icosa::cli {

void add_domain_option(CLI::App& command, DomainOptions& options) {
  command.add_option("--domain", options.domain_id,
                     "DDS domain id (0-232; default: the file's, else ICOSA_DOMAIN_ID, else 0)");
}

runtime::ParticipantConfig resolve_participant(const DomainOptions& options,
                                               runtime::ParticipantConfig base) {
  runtime::ParticipantConfig config = runtime::apply_environment(std::move(base));
  if (options.domain_id) {
    config.domain_id = *options.domain_id;
    config.domain_id_source = "--domain";
  }
  runtime::validate(config);
  return config;
}

int run_guarded(const std::function<int()>& body) {
  try {
    return body();
  } catch (const runtime::ConfigError& error) {
    fmt::print(stderr, "icosa: {}\n", error.what());
    return kExitUsageError;
  } catch (const runtime::UnknownComponentError& error) {
    fmt::print(stderr, "icosa: {}\n", error.what());
    return kExitUsageError;
  } catch (const std::exception& error) {
    fmt::print(stderr, "icosa: error: {}\n", error.what());
    return kExitFailure;
  }
}

void run_subcommand(const std::function<int()>& body) {
  const int code = run_guarded(body);
  if (code != kExitOk) throw CLI::RuntimeError(code);
}

bool interrupted_within(double seconds) { return runtime::wait_for_termination(seconds) != 0; }

}  // namespace icosa::cli
