#include <fmt/core.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "apps/cli/bag_commands.hpp"
#include "apps/cli/cli_common.hpp"
#include "components/recorder/bag_player.hpp"
#include "components/runtime/termination_signal.hpp"
#include "coordination/experiments/progress_line.hpp"
#include "sim/config/name_list.hpp"

namespace icosa::apps::cli {
namespace {

struct PlayCommandOptions {
  std::string bag;
  components::recorder::PlayOptions play;
  DomainOptions domain;
};

// "goal 1, robot_state 4".
std::string per_topic_text(const std::map<std::string, std::uint64_t>& counts) {
  std::string text;
  for (const auto& [topic, count] : counts) {
    text += fmt::format("{}{} {}", text.empty() ? "" : ", ", topic, count);
  }
  return text;
}

std::string plural(std::uint64_t count, const char* one, const char* many) {
  return fmt::format("{} {}", count, count == 1 ? one : many);
}

int play(const PlayCommandOptions& options) {
  auto participant =
      components::runtime::Participant::get_or_create(resolve_participant(options.domain));
  components::recorder::BagPlayer player(*participant, options.bag, options.play);
  const std::string topics = sim::config::join_names(player.played_topics());
  fmt::print(stderr, "play: {} ({:.1f} s) at rate {}: {}{}\n", options.bag, player.duration_s(),
             options.play.rate, topics.empty() ? "no topic" : topics,
             options.play.loop ? ", looping (Ctrl-C stops)" : "");
  for (const auto& line : player.warnings()) fmt::print(stderr, "play: {}\n", line);
  coordination::experiments::ProgressPrinter progress(
      stderr, coordination::experiments::is_terminal(stderr));
  int printed = 0;
  const auto stats = player.play(
      [] { return components::runtime::wait_for_termination(0.0) != 0; },
      [&](const components::recorder::PlayProgress& where) {
        // Every 250 ms on a terminal, every 2 s into a file.
        if (!progress.terminal() && printed++ % 8 != 0) return;
        const double percent =
            where.duration_s > 0 ? 100.0 * where.position_s / where.duration_s : 100.0;
        progress.print(fmt::format(
            "play: {:.1f} / {:.1f} s ({:.0f} %)  {} samples{}{}", where.position_s,
            where.duration_s, percent, where.published,
            where.undecodable > 0 ? fmt::format("  {} undecodable", where.undecodable) : "",
            where.pass > 1 ? fmt::format("  pass {}", where.pass) : ""));
      },
      [&](const std::string& warning) {
        progress.finish();  // the warning goes on a line of its own
        fmt::print(stderr, "play: {}\n", warning);
      });
  progress.finish();
  // One line: what went out, how late, and every sample that did not (and why).
  std::string line = fmt::format(
      "play: {} samples published; lateness median {:.0f} us, p99 {:.0f} us, max {:.0f} us",
      stats.published, stats.lateness_median_us, stats.lateness_p99_us, stats.lateness_max_us);
  if (stats.undecodable > 0) {
    line += fmt::format("; {} dropped ({})",
                        plural(stats.undecodable, "undecodable sample", "undecodable samples"),
                        per_topic_text(stats.undecodable_by_topic));
  }
  std::map<std::string, std::uint64_t> skipped;
  std::uint64_t skipped_samples = 0;
  for (const auto& topic : player.skipped_topics()) {
    skipped[topic.name] = topic.samples;
    skipped_samples += topic.samples;
  }
  if (skipped_samples > 0) {
    line += fmt::format("; {} of skipped topics ({})", plural(skipped_samples, "sample", "samples"),
                        per_topic_text(skipped));
  }
  if (const auto gaps = player.timeline().gaps().size(); gaps > 0) {
    line += fmt::format("; {} longer than {} s shortened", plural(gaps, "gap", "gaps"),
                        options.play.max_gap_s);
  }
  if (stats.refused > 0) line += fmt::format("; {} refused by Fast DDS", stats.refused);
  fmt::print("{}\n", line);
  return kExitOk;
}

}  // namespace

void add_play_command(CLI::App& app) {
  auto [command, options] = add_command<PlayCommandOptions>(
      app, "play", "Republish a bag's samples with their recorded timing, as live components would",
      play);
  command->add_option("bag", options->bag, "The bag file (from `icosa record`)")->required();
  command->add_option("--rate", options->play.rate, "Speed factor (2: twice as fast)")
      ->check(positive())
      ->capture_default_str();
  command->add_flag("--loop", options->play.loop, "Start again at the end until Ctrl-C");
  command->add_option("--topics", options->play.topics, "Play only these topics");
  command
      ->add_option("--start-offset", options->play.start_offset_s,
                   "Skip this many seconds of the bag's start (latched topics still go out)")
      ->check(CLI::NonNegativeNumber);
  command
      ->add_option("--max-gap", options->play.max_gap_s,
                   "Play any gap between two consecutive samples longer than this many seconds "
                   "of bag time as this long (a bag whose timestamps jump must not stall)")
      ->check(positive())
      ->capture_default_str();
  command->add_flag("--clock", options->play.clock,
                    "Also publish the recorded clock (off: a live world's clock is not disturbed)");
  command
      ->add_option("--delay", options->play.delay_s,
                   "Seconds to wait for readers to discover the player before the first sample")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  add_domain_option(*command, options->domain);
}

}  // namespace icosa::apps::cli
