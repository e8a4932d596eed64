#include "apps/cli/log_command.hpp"

#include <fmt/core.h>

#include <cctype>
#include <memory>
#include <optional>
#include <string>

#include "apps/cli/cli_common.hpp"
#include "apps/cli/topic_follower.hpp"
#include "components/runtime/log_level.hpp"

namespace icosa::apps::cli {
namespace {

struct LogOptions {
  std::string min_level = "debug";
  std::optional<std::string> component;
  std::optional<std::string> node;
  bool json = false;
  FollowLimits limits;
  DomainOptions domain;
};

// components::runtime::LogLevel in the order of msg::LogLevel, whose values the samples carry; -1
// for none.
int level_index(const std::string& name) {
  const auto level = components::runtime::log_level_from(name);
  return level ? static_cast<int>(*level) : -1;
}

// The sample's level: the dynamic type gives the enumerator's name ("LOG_WARNING").
int level_of(const nlohmann::ordered_json& value) {
  std::string name = value.get<std::string>();
  if (name.rfind("LOG_", 0) == 0) name = name.substr(4);
  for (char& c : name) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return level_index(name);
}

int follow_log(const LogOptions& options) {
  const int min_level = level_index(options.min_level);
  auto participant =
      components::runtime::Participant::get_or_create(resolve_participant(options.domain));
  return follow_topic(
      *participant, *components::runtime::find_topic("log"), std::nullopt, options.limits,
      [&](const nlohmann::ordered_json& entry) {
        const int level = level_of(entry["level"]);
        const std::string component = entry["component_name"].get<std::string>();
        const std::string node = entry["node"].get<std::string>();
        if (level < min_level) return false;
        if (options.component && component != *options.component) return false;
        if (options.node && node != *options.node) return false;
        const double stamp_s =
            entry["stamp"]["sec"].get<double>() + entry["stamp"]["nanosec"].get<double>() * 1e-9;
        const std::string level_name = level >= 0
                                           ? std::string(components::runtime::to_string(
                                                 static_cast<components::runtime::LogLevel>(level)))
                                           : "?";
        const std::string text = entry["text"].get<std::string>();
        if (options.json) {
          fmt::print("{}\n", nlohmann::ordered_json{{"stamp_s", stamp_s},
                                                    {"level", level_name},
                                                    {"node", node},
                                                    {"component", component},
                                                    {"text", text}}
                                 .dump());
        } else {
          fmt::print("{:.3f} {:<7} {} {}: {}\n", stamp_s, level_name, node, component, text);
        }
        return true;
      });
}

}  // namespace

void add_log_command(CLI::App& app) {
  auto [command, options] = add_command<LogOptions>(
      app, "log", "Follow what components log on the domain (the topic `log`), as it arrives",
      follow_log);
  command->add_option("--level", options->min_level, "only this level and above")
      ->check(CLI::IsMember(components::runtime::log_level_names()))
      ->capture_default_str();
  command->add_option("--component", options->component, "only this component (its name)");
  command->add_option("--node", options->node, "only this process (\"<host>/<pid>\")");
  command->add_flag("--json", options->json, "one JSON object per line");
  command->add_option("--count", options->limits.count, "exit after this many lines")
      ->check(positive());
  command
      ->add_option("--timeout", options->limits.timeout_s,
                   "fail if --count lines do not arrive within this many seconds")
      ->check(positive());
  add_domain_option(*command, options->domain);
}

}  // namespace icosa::apps::cli
