#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>

#include "components/runtime/participant.hpp"

namespace icosa::apps::cli {

// Exit codes of every subcommand.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;     // the work itself failed
inline constexpr int kExitUsageError = 2;  // bad file, flag, value or name

// The domain flag every DDS subcommand takes.
struct DomainOptions {
  std::optional<int> domain_id;
};
void add_domain_option(CLI::App& command, DomainOptions& options);

// Participant settings: `base` (e.g. from a file), then ICOSA_DOMAIN_ID /
// ICOSA_PARTITIONS, then --domain; validated (sim::config::ConfigError when out of range).
components::runtime::ParticipantConfig resolve_participant(
    const DomainOptions& options, components::runtime::ParticipantConfig base = {});

// Runs a subcommand body and turns the errors a user can cause into one line
// on stderr and a non-zero exit code.
int run_guarded(const std::function<int()>& body);

// A CLI11 check that a number is > 0 ("must be positive, got -3").
CLI::Validator positive();

// An option whose value must be > 0, its default shown in --help.
template <class T>
CLI::Option* add_positive_option(CLI::App& command, const std::string& name, T& value,
                                 const std::string& description) {
  return command.add_option(name, value, description)->capture_default_str()->check(positive());
}

// The whole of `text` as a finite number, or nullopt ("nan", "inf", "1e999", "3m" are not).
std::optional<double> finite_number(const std::string& text);

// Gives every floating-point option of `app` and its subcommands a check that the value is
// finite: CLI11 reads "nan" and "inf" as numbers, and NaN passes every range check.
void require_finite_numbers(CLI::App& app);

// Parses the command line and runs the chosen subcommand. Help exits 0; a
// malformed command line prints one line and exits kExitUsageError.
int parse_and_run(CLI::App& app, int argc, char** argv);

// Runs `body` guarded and hands a non-zero exit code to CLI11 (which main()
// returns): the shape of every subcommand callback.
void run_subcommand(const std::function<int()>& body);

// The shape of every subcommand: `name` under `parent` with an Options the caller's flags fill
// in, and `run(options)` as its guarded body (run_subcommand). The command's callback holds
// the options, so they live as long as the command.
template <class Options, class Run>
std::pair<CLI::App*, std::shared_ptr<Options>> add_command(CLI::App& parent,
                                                           const std::string& name,
                                                           const std::string& description,
                                                           Run run) {
  auto options = std::make_shared<Options>();
  CLI::App* command = parent.add_subcommand(name, description);
  command->callback([options, run] { run_subcommand([&] { return run(*options); }); });
  return {command, options};
}

// Waits up to `seconds` for SIGINT/SIGTERM; true when one arrived.
bool interrupted_within(double seconds);

// Calls `tick(elapsed_s)` every `period_s` until SIGINT/SIGTERM or, when `duration_s` > 0, until
// that many seconds have passed (the last wait is cut short to end on time).
void run_until_stopped(double duration_s, double period_s,
                       const std::function<void(double elapsed_s)>& tick);

}  // namespace icosa::apps::cli
