#include <fmt/core.h>

#include <ctime>
#include <memory>
#include <string>
#include <vector>

#include "apps/cli/bag_commands.hpp"
#include "apps/cli/cli_common.hpp"
#include "components/recorder/bag_error.hpp"
#include "components/recorder/topic_recorder.hpp"
#include "coordination/experiments/progress_line.hpp"

namespace icosa::apps::cli {
namespace {

struct RecordOptions {
  std::vector<std::string> topics;
  bool all = false;
  std::string output;
  double duration_s = 0.0;
  bool overwrite = false;
  DomainOptions domain;
};

// rosbag2's default name, as one file: icosa_2026_12_17-15_40_01.db3.
std::string default_bag_name() {
  const std::time_t now = std::time(nullptr);
  char text[64];
  std::strftime(text, sizeof text, "icosa_%Y_%m_%d-%H_%M_%S.db3", std::localtime(&now));
  return text;
}

std::vector<const components::runtime::TopicInfo*> chosen_topics(const RecordOptions& options) {
  if (options.all == !options.topics.empty()) {
    throw components::recorder::BagError("give either --topics NAME... or --all (topics: " +
                                         components::runtime::known_topic_names() + ")");
  }
  std::vector<const components::runtime::TopicInfo*> topics;
  if (options.all) {
    for (const auto& info : components::runtime::topic_catalog()) topics.push_back(&info);
    return topics;
  }
  for (const auto& name : options.topics) {
    const components::runtime::TopicInfo* info = components::runtime::find_topic(name);
    if (info == nullptr) {
      throw components::recorder::BagError("--topics: no topic '" + name + "' (topics: " +
                                           components::runtime::known_topic_names() + ")");
    }
    topics.push_back(info);
  }
  return topics;
}

std::string counts_text(const components::recorder::TopicRecorder& recorder) {
  std::string text;
  for (const auto& count : recorder.counts()) {
    text += fmt::format("{}{} {}", text.empty() ? "" : "  ", count.name, count.samples);
  }
  return text;
}

int record(const RecordOptions& options) {
  const auto topics = chosen_topics(options);
  const std::string bag = options.output.empty() ? default_bag_name() : options.output;
  auto participant =
      components::runtime::Participant::get_or_create(resolve_participant(options.domain));
  components::recorder::TopicRecorder recorder(*participant, topics, bag, options.overwrite);
  coordination::experiments::ProgressPrinter progress(
      stderr, coordination::experiments::is_terminal(stderr));
  const double period_s = progress.terminal() ? 0.5 : 2.0;
  fmt::print(stderr, "record: {} topic(s) into {}{}; Ctrl-C stops\n", topics.size(), bag,
             options.duration_s > 0 ? fmt::format(" for {} s", options.duration_s) : "");
  run_until_stopped(options.duration_s, period_s, [&](double elapsed_s) {
    progress.print(fmt::format("record: {:.1f} s  {}", elapsed_s, counts_text(recorder)));
  });
  recorder.stop();
  progress.finish();
  fmt::print("record: {} samples written to {} ({})\n", recorder.samples_written(), bag,
             counts_text(recorder));
  return kExitOk;
}

}  // namespace

void add_record_command(CLI::App& app) {
  auto [command, options] = add_command<RecordOptions>(
      app, "record",
      "Record topics of the domain into a bag: one SQLite file (rosbag2's sqlite3 layout) with "
      "every sample's CDR bytes and receive time. Ctrl-C (or --duration) stops it",
      record);
  command->add_option("--topics", options->topics, "Topics to record (see `icosa topic types`)");
  command->add_flag("--all", options->all, "Record every icosa topic");
  command->add_option("-o,--output", options->output,
                      "The bag file to write (default: icosa_<date>-<time>.db3 here)");
  command->add_option("--duration", options->duration_s, "Stop after this many seconds")
      ->check(positive());
  command->add_flag("--overwrite", options->overwrite, "Replace the output if it exists");
  add_domain_option(*command, options->domain);
}

}  // namespace icosa::apps::cli
