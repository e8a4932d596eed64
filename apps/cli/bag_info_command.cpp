#include <fmt/core.h>

#include <algorithm>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "apps/cli/bag_commands.hpp"
#include "apps/cli/cli_common.hpp"
#include "components/recorder/bag_reader.hpp"
#include "components/recorder/bag_timeline.hpp"

namespace icosa::apps::cli {
namespace {

struct InfoOptions {
  std::string bag;
  bool json = false;
};

std::string size_text(std::uint64_t bytes) {
  if (bytes >= (1ull << 30))
    return fmt::format("{:.1f} GiB", static_cast<double>(bytes) / (1ull << 30));
  if (bytes >= (1ull << 20))
    return fmt::format("{:.1f} MiB", static_cast<double>(bytes) / (1ull << 20));
  if (bytes >= (1ull << 10))
    return fmt::format("{:.1f} KiB", static_cast<double>(bytes) / (1ull << 10));
  return fmt::format("{} B", bytes);
}

nlohmann::ordered_json info_json(const components::recorder::BagSummary& summary,
                                 const components::recorder::BagTimeline& timeline) {
  nlohmann::ordered_json topics = nlohmann::ordered_json::array();
  for (const auto& entry : summary.topics) {
    topics.push_back({{"name", entry.topic.name},
                      {"type", entry.topic.type},
                      {"serialization_format", entry.topic.serialization_format},
                      {"count", entry.count}});
  }
  return {{"file", summary.file.string()},
          {"size_bytes", summary.size_bytes},
          {"storage_identifier", "sqlite3"},
          {"duration_s", summary.duration_s()},
          {"start_ns", summary.start_ns},
          {"end_ns", summary.end_ns},
          {"messages", summary.messages},
          {"closed", summary.closed},
          {"max_gap_s", components::recorder::kDefaultMaxGapS},
          {"long_gaps", timeline.gaps().size()},
          {"longest_gap_s", static_cast<double>(timeline.longest_gap_ns()) * 1e-9},
          {"play_duration_s", static_cast<double>(timeline.duration_ns()) * 1e-9},
          {"topics", topics}};
}

// The line about gaps longer than `icosa play`'s default --max-gap, when there are any.
void print_gaps(const components::recorder::BagSummary& summary,
                const components::recorder::BagTimeline& timeline) {
  const auto& gaps = timeline.gaps();
  if (gaps.empty()) return;
  const auto longest = std::max_element(gaps.begin(), gaps.end(), [](const auto& a, const auto& b) {
    return a.length_ns < b.length_ns;
  });
  std::string topic = "?";
  for (const auto& entry : summary.topics) {
    if (entry.topic.id == longest->topic_id) topic = entry.topic.name;
  }
  fmt::print(
      "Gaps:              {} longer than {} s (the longest {}, before the {} sample at {}); "
      "`icosa play` plays each as {} s (--max-gap), {:.3f}s in all\n",
      gaps.size(), components::recorder::kDefaultMaxGapS,
      components::recorder::gap_text(longest->length_ns), topic,
      components::recorder::bag_time_text(longest->timestamp_ns),
      components::recorder::kDefaultMaxGapS, static_cast<double>(timeline.duration_ns()) * 1e-9);
}

// The text `ros2 bag info` prints, with the gaps.
void print_info(const components::recorder::BagSummary& summary,
                const components::recorder::BagTimeline& timeline) {
  fmt::print("Files:             {}\n", summary.file.string());
  fmt::print("Bag size:          {}\n", size_text(summary.size_bytes));
  fmt::print("Storage id:        sqlite3\n");
  fmt::print("Duration:          {:.3f}s\n", summary.duration_s());
  if (summary.messages > 0) {
    fmt::print("Start:             {}\n", components::recorder::bag_time_text(summary.start_ns));
    fmt::print("End:               {}\n", components::recorder::bag_time_text(summary.end_ns));
  }
  print_gaps(summary, timeline);
  fmt::print("Messages:          {}\n", summary.messages);
  fmt::print(
      "Closed:            {}\n",
      summary.closed ? "yes" : "no (its recorder did not stop cleanly; all it committed is here)");
  const char* label = "Topic information: ";
  for (const auto& entry : summary.topics) {
    fmt::print("{}Topic: {} | Type: {} | Count: {} | Serialization Format: {}\n", label,
               entry.topic.name, entry.topic.type, entry.count, entry.topic.serialization_format);
    label = "                   ";
  }
}

int info(const InfoOptions& options) {
  components::recorder::BagReader reader(options.bag);
  const components::recorder::BagSummary summary = reader.summary();
  // The timeline `icosa play` uses (with its default --max-gap): so a bag whose timestamps jump
  // shows it here, before anyone plays it.
  const auto timeline = components::recorder::BagTimeline::of(
      reader, components::recorder::max_gap_ns_of(components::recorder::kDefaultMaxGapS));
  if (options.json) {
    fmt::print("{}\n", info_json(summary, timeline).dump(2));
  } else {
    print_info(summary, timeline);
  }
  return kExitOk;
}

}  // namespace

void add_bag_commands(CLI::App& app) {
  CLI::App* bag = app.add_subcommand("bag", "Inspect bags written by `icosa record`");
  auto [command, options] = add_command<InfoOptions>(
      *bag, "info", "Duration, start, end and per-topic type and count of a bag", info);
  command->add_option("bag", options->bag, "The bag file")->required();
  command->add_flag("--json", options->json, "Print JSON instead of text");
}

}  // namespace icosa::apps::cli
