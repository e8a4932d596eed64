#include "apps/cli/topic_commands.hpp"

#include <fmt/core.h>

#include <chrono>
#include <cmath>
#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <thread>

#include "apps/cli/cli_common.hpp"
#include "apps/cli/listing_output.hpp"
#include "apps/cli/topic_follower.hpp"
#include "components/introspection/dynamic_json.hpp"
#include "components/introspection/dynamic_topic_reader.hpp"
#include "components/introspection/topic_discovery.hpp"
#include "sim/config/config_error.hpp"

namespace icosa::apps::cli {
namespace {

using SteadyClock = std::chrono::steady_clock;

struct ListOptions {
  double wait_s = 1.5;
  bool json = false;
  DomainOptions domain;
};

struct EchoOptions {
  std::string topic;
  std::optional<std::uint32_t> robot_id;
  bool json = false;
  std::optional<int> count;
  std::optional<double> timeout_s;
  DomainOptions domain;
};

struct HzOptions {
  std::string topic;
  std::optional<std::uint32_t> robot_id;
  int window = 200;
  std::optional<double> duration_s;
  DomainOptions domain;
};

// The catalog entry for `name`, checked against --robot before any DDS work.
const components::runtime::TopicInfo& require_topic(const std::string& name,
                                                    const std::optional<std::uint32_t>& robot_id) {
  const components::runtime::TopicInfo* info = components::runtime::find_topic(name);
  if (info == nullptr) {
    throw sim::config::ConfigError("unknown topic '" + name +
                                   "'; known topics: " + components::runtime::known_topic_names());
  }
  if (robot_id && !info->has_robot_id) {
    throw sim::config::ConfigError("topic '" + name +
                                   "' is not keyed by robot_id; --robot does not apply");
  }
  return *info;
}

// The catalog (topic_table.hpp), with no DDS: the table docs/runtime.md shows.
int list_topic_types(bool markdown) {
  if (markdown) {
    fmt::print(
        "| topic | type | key | QoS preset | reliability | durability | history | rate | "
        "what |\n|---|---|---|---|---|---|---|---|---|\n");
  }
  for (const auto& topic : components::runtime::topic_catalog()) {
    const auto qos = components::runtime::describe(topic.qos);
    std::string type(topic.type_name);
    type = type.substr(type.rfind(':') + 1);
    if (markdown) {
      fmt::print("| `{}` | `{}` | {} | {} | {} | {} | {} | {} | {} |\n", topic.name, type,
                 topic.key, components::runtime::to_string(topic.qos), qos.reliability,
                 qos.durability, qos.history, topic.rate, topic.description);
    } else {
      fmt::print("{:<18} {:<16} {:<20} {:<12} {}\n", topic.name, type, topic.key,
                 components::runtime::to_string(topic.qos), topic.description);
    }
  }
  return kExitOk;
}

int list_topics(const ListOptions& options) {
  components::introspection::TopicDiscovery discovery;
  auto participant = components::runtime::Participant::create_with_listener(
      resolve_participant(options.domain), &discovery);
  if (interrupted_within(options.wait_s)) return kExitOk;
  const auto topics = discovery.topics();
  participant->native()->set_listener(nullptr);
  if (options.json) {
    print_json_array(topics, [](const auto& t) {
      return nlohmann::ordered_json{
          {"topic", t.name}, {"type", t.type_name}, {"writers", t.writers}, {"readers", t.readers}};
    });
    return kExitOk;
  }
  if (topics.empty()) {
    print_nothing_seen("topics", participant->config().domain_id, options.wait_s);
    return kExitOk;
  }
  fmt::print("{:<20} {:<32} {:>7} {:>7}\n", "TOPIC", "TYPE", "WRITERS", "READERS");
  for (const auto& t : topics) {
    fmt::print("{:<20} {:<32} {:>7} {:>7}\n", t.name, t.type_name, t.writers, t.readers);
  }
  return kExitOk;
}

int echo_topic(const EchoOptions& options) {
  const components::runtime::TopicInfo& topic = require_topic(options.topic, options.robot_id);
  auto participant =
      components::runtime::Participant::get_or_create(resolve_participant(options.domain));
  return follow_topic(*participant, topic, options.robot_id, {options.count, options.timeout_s},
                      [&](const nlohmann::ordered_json& sample) {
                        if (options.json) {
                          fmt::print("{}\n", sample.dump());
                        } else {
                          fmt::print("{}---\n",
                                     components::introspection::to_readable_text(sample));
                        }
                        return true;
                      });
}

struct RateStats {
  double rate_hz, min_s, max_s, std_dev_s;
  std::size_t intervals;
};

RateStats rate_of(const std::deque<SteadyClock::time_point>& arrivals) {
  RateStats stats{0, 0, 0, 0, arrivals.size() < 2 ? 0 : arrivals.size() - 1};
  if (stats.intervals == 0) return stats;
  double sum = 0, sum_sq = 0;
  stats.min_s = 1e300;
  for (std::size_t i = 1; i < arrivals.size(); ++i) {
    const double dt = std::chrono::duration<double>(arrivals[i] - arrivals[i - 1]).count();
    sum += dt;
    sum_sq += dt * dt;
    stats.min_s = std::min(stats.min_s, dt);
    stats.max_s = std::max(stats.max_s, dt);
  }
  const double n = static_cast<double>(stats.intervals);
  const double mean = sum / n;
  stats.rate_hz = mean > 0 ? 1.0 / mean : 0.0;
  stats.std_dev_s = std::sqrt(std::max(0.0, sum_sq / n - mean * mean));
  return stats;
}

int topic_rate(const HzOptions& options) {
  const components::runtime::TopicInfo& topic = require_topic(options.topic, options.robot_id);
  auto participant =
      components::runtime::Participant::get_or_create(resolve_participant(options.domain));
  Mailbox<SteadyClock::time_point> mailbox;
  components::introspection::DynamicTopicReader reader(
      *participant, topic, options.robot_id,
      [&](nlohmann::ordered_json) { mailbox.push(SteadyClock::now()); });
  std::deque<SteadyClock::time_point> window;  // arrival times, stamped as they came
  run_until_stopped(options.duration_s.value_or(0.0), 1.0, [&](double) {
    for (const auto arrival : mailbox.take_all()) {
      window.push_back(arrival);
      while (window.size() > static_cast<std::size_t>(options.window) + 1) window.pop_front();
    }
    const RateStats stats = rate_of(window);
    if (stats.intervals == 0) {
      fmt::print("no samples yet on '{}'\n", topic.name);
    } else {
      fmt::print(
          "average rate: {:.3f} Hz  min: {:.4f} s  max: {:.4f} s  std dev: {:.5f} s  window: "
          "{}\n",
          stats.rate_hz, stats.min_s, stats.max_s, stats.std_dev_s, stats.intervals);
    }
    std::fflush(stdout);
  });
  return kExitOk;
}

}  // namespace

void add_topic_commands(CLI::App& app) {
  CLI::App* topic = app.add_subcommand("topic", "Inspect topics on the DDS domain");
  topic->require_subcommand(0, 1);  // parse_and_run names a missing one

  auto [list_cmd, list] = add_command<ListOptions>(
      *topic, "list", "List the topics that writers or readers on the domain use", list_topics);
  list_cmd->add_option("--wait", list->wait_s, "seconds to listen for discovery")
      ->check(CLI::Range(0.0, 3600.0))
      ->capture_default_str();
  list_cmd->add_flag("--json", list->json, "print JSON");
  add_domain_option(*list_cmd, list->domain);

  auto [types_cmd, markdown] = add_command<bool>(
      *topic, "types", "List icosa's topics with their types, keys, QoS and rates (no DDS needed)",
      list_topic_types);
  types_cmd->add_flag("--markdown", *markdown, "the table of docs/runtime.md");

  auto [echo_cmd, echo] = add_command<EchoOptions>(
      *topic, "echo", "Print the samples of a topic as they arrive", echo_topic);
  echo_cmd->add_option("topic", echo->topic, "topic name (see `icosa topic list`)")->required();
  echo_cmd->add_option("--robot", echo->robot_id, "only this robot_id (a DDS content filter)");
  echo_cmd->add_flag("--json", echo->json, "one JSON object per line");
  echo_cmd->add_option("--count", echo->count, "exit after this many samples")->check(positive());
  echo_cmd
      ->add_option("--timeout", echo->timeout_s,
                   "fail if --count samples do not arrive within this many seconds")
      ->check(positive());
  add_domain_option(*echo_cmd, echo->domain);

  auto [hz_cmd, hz] = add_command<HzOptions>(
      *topic, "hz", "Print the rate at which a topic's samples arrive, once a second", topic_rate);
  hz_cmd->add_option("topic", hz->topic, "topic name")->required();
  hz_cmd->add_option("--robot", hz->robot_id, "only this robot_id");
  add_positive_option(*hz_cmd, "--window", hz->window, "intervals averaged");
  hz_cmd->add_option("--duration", hz->duration_s, "stop after this many seconds")
      ->check(positive());
  add_domain_option(*hz_cmd, hz->domain);
}

}  // namespace icosa::apps::cli
