#include <fmt/core.h>

#include <ctime>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "apps/icosa/bag_commands.hpp"
#include "apps/icosa/cli_common.hpp"
#include "components/recorder/bag_reader.hpp"

namespace icosa::cli {
namespace {

struct InfoOptions {
  std::string bag;
  bool json = false;
};

// "Dec 17 2026 15:40:01.123456789 (1797608401.123456789)", local time as ros2 bag info shows.
std::string time_text(std::int64_t ns) {
  const std::time_t seconds = static_cast<std::time_t>(ns / 1000000000);
  const long nanos = static_cast<long>(ns % 1000000000);
  char text[64];
  std::strftime(text, sizeof text, "%b %e %Y %H:%M:%S", std::localtime(&seconds));
  return fmt::format("{}.{:09d} ({}.{:09d})", text, nanos, static_cast<long long>(seconds), nanos);
}

std::string size_text(std::uint64_t bytes) {
  if (bytes >= (1ull << 30))
    return fmt::format("{:.1f} GiB", static_cast<double>(bytes) / (1ull << 30));
  if (bytes >= (1ull << 20))
    return fmt::format("{:.1f} MiB", static_cast<double>(bytes) / (1ull << 20));
  if (bytes >= (1ull << 10))
    return fmt::format("{:.1f} KiB", static_cast<double>(bytes) / (1ull << 10));
  return fmt::format("{} B", bytes);
}

int info(const InfoOptions& options) {
  recorder::BagReader reader(options.bag);
  const recorder::BagSummary summary = reader.summary();
  if (options.json) {
    nlohmann::ordered_json topics = nlohmann::ordered_json::array();
    for (const auto& entry : summary.topics) {
      topics.push_back({{"name", entry.topic.name},
                        {"type", entry.topic.type},
                        {"serialization_format", entry.topic.serialization_format},
                        {"count", entry.count}});
    }
    fmt::print("{}\n", nlohmann::ordered_json{{"file", summary.file.string()},
                                              {"size_bytes", summary.size_bytes},
                                              {"storage_identifier", "sqlite3"},
                                              {"duration_s", summary.duration_s()},
                                              {"start_ns", summary.start_ns},
                                              {"end_ns", summary.end_ns},
                                              {"messages", summary.messages},
                                              {"closed", summary.closed},
                                              {"topics", topics}}
                           .dump(2));
    return kExitOk;
  }
  fmt::print("Files:             {}\n", summary.file.string());
  fmt::print("Bag size:          {}\n", size_text(summary.size_bytes));
  fmt::print("Storage id:        sqlite3\n");
  fmt::print("Duration:          {:.3f}s\n", summary.duration_s());
  if (summary.messages > 0) {
    fmt::print("Start:             {}\n", time_text(summary.start_ns));
    fmt::print("End:               {}\n", time_text(summary.end_ns));
  }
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
  return kExitOk;
}

}  // namespace

void add_bag_commands(CLI::App& app) {
  CLI::App* bag = app.add_subcommand("bag", "Inspect bags written by `icosa record`");
  auto options = std::make_shared<InfoOptions>();
  CLI::App* command =
      bag->add_subcommand("info", "Duration, start, end and per-topic type and count of a bag");
  command->add_option("bag", options->bag, "The bag file")->required();
  command->add_flag("--json", options->json, "Print JSON instead of text");
  command->callback([options] { run_subcommand([&] { return info(*options); }); });
}

}  // namespace icosa::cli
