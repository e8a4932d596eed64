#include "apps/cli/security_command.hpp"

#include <fmt/core.h>
#include <fmt/ranges.h>

#include <ctime>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "apps/cli/cli_common.hpp"
#include "components/security/security_error.hpp"
#include "components/security/security_files.hpp"
#include "components/security/security_init.hpp"

namespace icosa::apps::cli {
namespace {

using Clock = std::chrono::system_clock;

struct InitOptions {
  std::string dir;
  std::vector<std::string> participants;
  std::vector<std::string> commanders;
  std::string partition = "real_robots";
  double days = 365;
  std::optional<std::string> valid_from;
  std::optional<std::string> valid_until;
  bool force = false;
};

struct CheckOptions {
  std::string dir;
  std::string identity;
};

// "2026-12-17" or "2026-12-17T08:30:00" (UTC).
Clock::time_point parse_utc(const std::string& text, const char* flag) {
  std::tm tm{};
  const char* end = strptime(text.c_str(), "%Y-%m-%dT%H:%M:%S", &tm);
  if (end == nullptr || *end != '\0') {
    tm = {};
    end = strptime(text.c_str(), "%Y-%m-%d", &tm);
  }
  if (end == nullptr || *end != '\0') {
    throw components::security::SecurityError(
        std::string(flag) + " '" + text +
        "' is not a UTC date (2026-12-17 or 2026-12-17T08:30:00)");
  }
  return Clock::from_time_t(timegm(&tm));
}

int init(const InitOptions& options) {
  components::security::SecurityInitOptions init;
  init.dir = options.dir;
  init.participants = options.participants;
  init.commanders = options.commanders;
  init.real_robot_partition = options.partition;
  init.valid_from = options.valid_from ? parse_utc(*options.valid_from, "--valid-from")
                                       : Clock::now() - std::chrono::minutes(5);  // clock skew
  init.valid_until =
      options.valid_until
          ? parse_utc(*options.valid_until, "--valid-until")
          : init.valid_from + std::chrono::seconds(static_cast<long long>(options.days * 86400.0));
  init.overwrite = options.force;
  components::security::init_security(init);
  fmt::print("icosa security: wrote {} identities to {} (details in security.json)\n",
             options.participants.size(), options.dir);
  fmt::print("  only [{}] may write muscle_command and goal in partition '{}'\n",
             fmt::join(options.commanders, ", "), options.partition);
  fmt::print("  keep {}/ca/ (the CAs' keys) off the robots\n", options.dir);
  return kExitOk;
}

int check(const CheckOptions& options) {
  components::security::check_security_files(options.dir, options.identity);
  fmt::print("icosa security: the files of '{}' in {} are valid\n", options.identity, options.dir);
  return kExitOk;
}

}  // namespace

void add_security_commands(CLI::App& app) {
  CLI::App* group = app.add_subcommand("security", "Create and check DDS Security files");
  group->require_subcommand(0, 1);

  auto [init_cmd, init_options] = add_command<InitOptions>(
      *group, "init",
      "Create CAs, one identity per participant, governance and permissions (signed) in DIR", init);
  init_cmd->add_option("dir", init_options->dir, "output directory")->required();
  init_cmd
      ->add_option("--participants", init_options->participants,
                   "participant names (one identity each), comma separated")
      ->delimiter(',')
      ->required();
  init_cmd
      ->add_option("--commanders", init_options->commanders,
                   "participants that may write muscle_command/goal to real robots")
      ->delimiter(',');
  init_cmd->add_option("--partition", init_options->partition, "the real robots' partition")
      ->capture_default_str();
  add_positive_option(*init_cmd, "--days", init_options->days, "validity in days from now");
  init_cmd->add_option("--valid-from", init_options->valid_from,
                       "start of validity, UTC (default: now)");
  init_cmd->add_option("--valid-until", init_options->valid_until,
                       "end of validity, UTC (default: --days after the start)");
  init_cmd->add_flag("--force", init_options->force, "replace an existing set in DIR");

  auto [check_cmd, check_options] = add_command<CheckOptions>(
      *group, "check", "Check one identity's files: present, valid now, signed by their CAs",
      check);
  check_cmd->add_option("dir", check_options->dir, "directory from `icosa security init`")
      ->required();
  check_cmd->add_option("--identity", check_options->identity, "participant name")->required();
}

}  // namespace icosa::apps::cli
