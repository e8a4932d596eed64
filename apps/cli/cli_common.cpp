#include "apps/cli/cli_common.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <vector>

#include <fmt/core.h>

#include "components/runtime/termination_signal.hpp"
#include "sim/config/name_list.hpp"
#include "sim/config/user_error.hpp"

namespace icosa::apps::cli {

void add_domain_option(CLI::App& command, DomainOptions& options) {
  command.add_option("--domain", options.domain_id,
                     "DDS domain id (0-232; default: the file's, else ICOSA_DOMAIN_ID, else 0)");
}

components::runtime::ParticipantConfig resolve_participant(
    const DomainOptions& options, components::runtime::ParticipantConfig base) {
  components::runtime::ParticipantConfig config =
      components::runtime::apply_environment(std::move(base));
  if (options.domain_id) {
    config.domain_id = *options.domain_id;
    config.domain_id_source = "--domain";
  }
  components::runtime::validate(config);
  return config;
}

int run_guarded(const std::function<int()>& body) {
  try {
    return body();
  } catch (const sim::config::UserError& error) {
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

CLI::Validator positive() {
  return CLI::Validator(
      [](std::string& text) {
        double value = 0.0;
        if (!CLI::detail::lexical_cast(text, value) || !(value > 0.0)) {
          return "must be a positive number, got " + text;
        }
        return std::string();
      },
      "POSITIVE");
}

std::optional<double> finite_number(const std::string& text) {
  if (text.empty() || std::isspace(static_cast<unsigned char>(text.front()))) return std::nullopt;
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(value)) {
    return std::nullopt;
  }
  return value;
}

void require_finite_numbers(CLI::App& app) {
  const CLI::Validator finite(
      [](std::string& text) {
        double value = 0.0;
        // Text CLI11 cannot read as a number is left to its own conversion error.
        if (CLI::detail::lexical_cast(text, value) && !finite_number(text)) {
          return "must be a finite number, got " + text;
        }
        return std::string();
      },
      "");
  for (CLI::Option* option : app.get_options()) {
    if (option->get_type_name().find("FLOAT") != std::string::npos) option->check(finite);
  }
  for (CLI::App* command : app.get_subcommands({})) require_finite_numbers(*command);
}

int parse_and_run(CLI::App& app, int argc, char** argv) {
  require_finite_numbers(app);
  try {
    app.parse(argc, argv);
    // A command group (icosa, icosa topic, ...) given without its command.
    for (const CLI::App* group = &app; group != nullptr;) {
      const auto chosen = group->get_subcommands();
      if (!chosen.empty()) {
        group = chosen.front();
        continue;
      }
      const auto choices = group->get_subcommands({});
      if (choices.empty()) break;
      std::vector<std::string> names;
      for (const auto* choice : choices) names.push_back(choice->get_name());
      fmt::print(stderr, "icosa: '{}' needs a command: {} (see --help)\n", group->get_name(),
                 sim::config::join_names(names));
      return kExitUsageError;
    }
  } catch (const CLI::RuntimeError& error) {
    return error.get_exit_code();  // a subcommand's own result
  } catch (const CLI::ParseError& error) {
    if (error.get_exit_code() == 0) return app.exit(error);  // --help
    fmt::print(stderr, "icosa: {} (see --help)\n", error.what());
    return kExitUsageError;
  }
  return kExitOk;
}

bool interrupted_within(double seconds) {
  return components::runtime::wait_for_termination(seconds) != 0;
}

void run_until_stopped(double duration_s, double period_s,
                       const std::function<void(double elapsed_s)>& tick) {
  const auto start = std::chrono::steady_clock::now();
  for (;;) {
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    double wait_s = period_s;
    if (duration_s > 0) {
      if (elapsed >= duration_s) return;
      wait_s = std::min(wait_s, duration_s - elapsed);
    }
    if (interrupted_within(wait_s)) return;
    tick(elapsed + wait_s);
  }
}

}  // namespace icosa::apps::cli
