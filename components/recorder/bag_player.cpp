#include "components/recorder/bag_player.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <thread>

#include "components/recorder/bag_error.hpp"
#include "components/recorder/bag_reader.hpp"
#include "components/recorder/raw_topic_writer.hpp"

namespace icosa::recorder {
namespace {

using SteadyClock = std::chrono::steady_clock;
constexpr auto kPollPeriod = std::chrono::milliseconds(50);
constexpr auto kProgressPeriod = std::chrono::milliseconds(250);
// The longest wait for one sample [s] (~31.7 years): a steady-clock time point is int64 ns, so
// a wait scaled by a tiny --rate must be capped before it is added to now.
constexpr double kMaxWaitS = 1e9;
// Shortened gaps named one line each; the rest are counted on one more line.
constexpr std::size_t kGapLines = 5;

std::string bag_topic_names(const BagReader& reader) {
  std::string names;
  for (const auto& topic : reader.topics()) names += (names.empty() ? "" : ", ") + topic.name;
  return names.empty() ? "none" : names;
}

double percentile(std::vector<double>& values, double fraction) {
  if (values.empty()) return 0.0;
  const auto index = static_cast<std::size_t>(fraction * static_cast<double>(values.size() - 1));
  std::nth_element(values.begin(), values.begin() + static_cast<long>(index), values.end());
  return values[index];
}

// The wall time from a pass's start to a message `play_ns` of play time later at `rate`,
// computed in double seconds and capped (a tiny rate would overflow int64 ns).
SteadyClock::duration wall_offset(std::int64_t play_ns, double rate) {
  double seconds = static_cast<double>(std::max<std::int64_t>(play_ns, 0)) * 1e-9 / rate;
  if (!(seconds < kMaxWaitS)) seconds = kMaxWaitS;
  return std::chrono::duration_cast<SteadyClock::duration>(std::chrono::duration<double>(seconds));
}

// "10", "0.5": a --max-gap as the user typed it.
std::string seconds_text(double seconds) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", seconds);
  return text;
}

}  // namespace

BagPlayer::BagPlayer(runtime::Participant& participant, const std::filesystem::path& bag,
                     PlayOptions options)
    : bag_(bag),
      reader_(std::make_unique<BagReader>(bag)),
      options_(std::move(options)),
      timeline_(max_gap_ns_of(options_.max_gap_s)) {
  // The options are numbers from a command line: NaN and infinities are refused here, so the
  // arithmetic below only meets finite values in range.
  if (!(options_.rate > 0.0) || !std::isfinite(options_.rate)) {
    throw BagError("--rate must be positive");
  }
  if (!(options_.start_offset_s >= 0.0) || !std::isfinite(options_.start_offset_s)) {
    throw BagError("--start-offset must be a number of seconds, 0 or more");
  }
  if (!(options_.delay_s >= 0.0) || !(options_.delay_s <= kMaxWaitS)) {
    throw BagError("--delay must be a number of seconds, 0 or more");
  }
  for (const auto& name : options_.topics) {
    if (reader_->find_topic(name) == nullptr) {
      throw BagError(bag.string() + ": has no topic '" + name + "' (it has " +
                     bag_topic_names(*reader_) + ")");
    }
  }
  if (options_.clock && reader_->find_topic("clock") == nullptr) {
    throw BagError(bag.string() + ": --clock: the bag has no recorded clock topic");
  }
  // Every message row is checked here, before any DDS entity exists.
  const BagSummary summary = reader_->summary();
  struct Choice {
    const BagTopic* topic;
    const runtime::TopicInfo* info;
  };
  std::vector<Choice> chosen;
  for (const auto& entry : summary.topics) {
    const BagTopic& topic = *reader_->find_topic(entry.topic.name);
    const bool named = std::find(options_.topics.begin(), options_.topics.end(), topic.name) !=
                       options_.topics.end();
    if (!options_.topics.empty() && !named) continue;
    if (topic.name == "clock" && !options_.clock) continue;
    const runtime::TopicInfo* info = runtime::find_topic(topic.name);
    std::string reason;
    if (info == nullptr) {
      reason = "not an icosa topic";
    } else if (info->type_name != topic.type) {
      reason = "icosa's " + topic.name + " is " + std::string(info->type_name);
    } else if (topic.serialization_format != "cdr") {
      reason = "serialized as '" + topic.serialization_format + "', not 'cdr'";
    }
    if (reason.empty()) {
      chosen.push_back({&topic, info});
      continue;
    }
    if (named) {  // asked for by name: a mistake, not something to skip quietly
      const std::string what =
          info == nullptr ? "is not an icosa topic (its type is " + topic.type + ")"
          : info->type_name != topic.type
              ? "has type " + topic.type + ", not icosa's " + std::string(info->type_name)
              : "is serialized as '" + topic.serialization_format + "', not 'cdr'";
      throw BagError(bag.string() + ": topic '" + topic.name + "' " + what);
    }
    skipped_.push_back({topic.name, topic.type, reason, entry.count});
  }
  if (chosen.empty() && !skipped_.empty()) {
    std::string what;
    for (const auto& skipped : skipped_) {
      what +=
          (what.empty() ? "" : "; ") + skipped.name + " (" + skipped.type + "): " + skipped.reason;
    }
    throw BagError(bag.string() + ": nothing to play: " + what);
  }
  timeline_ = BagTimeline::of(*reader_, timeline_.max_gap_ns());
  for (const auto& [topic, info] : chosen) {
    writers_.push_back(std::make_unique<RawTopicWriter>(participant, *info));
    played_.emplace(topic->id, Played{writers_.back().get(), topic->name});
    played_ids_.push_back(topic->id);
    if (info->qos == runtime::QosPreset::latched) latched_ids_.push_back(topic->id);
  }
}

BagPlayer::~BagPlayer() = default;

double BagPlayer::duration_s() const { return static_cast<double>(timeline_.duration_ns()) * 1e-9; }

std::vector<std::string> BagPlayer::played_topics() const {
  std::vector<std::string> names;
  for (const auto& writer : writers_) names.emplace_back(writer->topic().name);
  return names;
}

std::string BagPlayer::topic_name(std::int64_t bag_topic_id) const {
  for (const auto& topic : reader_->topics()) {
    if (topic.id == bag_topic_id) return topic.name;
  }
  return "?";
}

std::vector<std::string> BagPlayer::warnings() const {
  std::vector<std::string> lines;
  for (const auto& skipped : skipped_) {
    lines.push_back(bag_.string() + ": skipping " + skipped.name + " (" + skipped.type + ", " +
                    std::to_string(skipped.samples) +
                    (skipped.samples == 1 ? " sample): " : " samples): ") + skipped.reason);
  }
  const auto& gaps = timeline_.gaps();
  const std::string max_gap = seconds_text(options_.max_gap_s);
  for (std::size_t i = 0; i < std::min(gaps.size(), kGapLines); ++i) {
    lines.push_back(bag_.string() + ": the " + topic_name(gaps[i].topic_id) + " sample at " +
                    bag_time_text(gaps[i].timestamp_ns) + " comes " + gap_text(gaps[i].length_ns) +
                    " after the " + topic_name(gaps[i].previous_topic_id) + " sample at " +
                    bag_time_text(gaps[i].previous_ns()) + "; shortened to " + max_gap +
                    " s (--max-gap)");
  }
  if (gaps.size() > kGapLines) {
    lines.push_back(bag_.string() + ": and " + std::to_string(gaps.size() - kGapLines) +
                    " more gaps longer than " + max_gap + " s, each played as " + max_gap + " s");
  }
  return lines;
}

bool BagPlayer::publish(const BagMessage& message, PlayStats& stats,
                        const std::function<void(const std::string&)>& warn) {
  const auto found = played_.find(message.topic_id);
  if (found == played_.end()) return false;  // the cursors ask for played topics only
  const Played& topic = found->second;
  switch (topic.writer->write(message.data)) {
    case RawTopicWriter::WriteResult::written:
      ++stats.published;
      return true;
    case RawTopicWriter::WriteResult::refused:
      ++stats.refused;
      return false;
    case RawTopicWriter::WriteResult::undecodable:
      break;
  }
  ++stats.undecodable;
  if (++stats.undecodable_by_topic[topic.name] == 1 && warn) {
    warn(bag_.string() + ": a " + topic.name + " sample at " + bag_time_text(message.timestamp_ns) +
         " (" + std::to_string(message.data.size()) + " bytes) does not decode as " +
         std::string(topic.writer->topic().type_name) +
         "; dropping such samples, counted at the end");
  }
  return false;
}

std::uint64_t BagPlayer::publish_latched_before(
    const std::optional<std::int64_t>& before_ns, PlayStats& stats,
    const std::function<void(const std::string&)>& warn) {
  if (latched_ids_.empty()) return 0;
  std::uint64_t published = 0;
  // Past the bag's end: all of them.
  auto cursor = before_ns
                    ? reader_->messages_before(*before_ns, latched_ids_)
                    : reader_->messages(std::numeric_limits<std::int64_t>::min(), latched_ids_);
  while (auto message = cursor.next()) published += publish(*message, stats, warn) ? 1 : 0;
  return published;
}

PlayStats BagPlayer::play(const std::function<bool()>& stop,
                          const std::function<void(const PlayProgress&)>& progress,
                          const std::function<void(const std::string&)>& warn) {
  PlayStats stats;
  if (played_ids_.empty()) return stats;
  const auto delay_end =
      SteadyClock::now() + wall_offset(static_cast<std::int64_t>(options_.delay_s * 1e9), 1.0);
  while (SteadyClock::now() < delay_end) {
    if (stop()) return stats;
    std::this_thread::sleep_until(std::min(delay_end, SteadyClock::now() + kPollPeriod));
  }

  std::vector<double> lateness_us;  // of this pass (a looping player must not grow)
  const auto finish = [&] {
    stats.lateness_max_us =
        lateness_us.empty() ? 0.0 : *std::max_element(lateness_us.begin(), lateness_us.end());
    stats.lateness_p99_us = percentile(lateness_us, 0.99);
    stats.lateness_median_us = percentile(lateness_us, 0.5);
    return stats;
  };
  // The start offset in play time. Compared as doubles first: offset * 1e9 may not fit an
  // int64, and an offset past the end plays no message (only the latched ones before it).
  const std::int64_t duration_ns = timeline_.duration_ns();
  const double offset_ns_d = options_.start_offset_s * 1e9;
  const bool past_end = offset_ns_d > static_cast<double>(duration_ns);
  const std::int64_t offset_ns = offset_ns_d >= static_cast<double>(duration_ns)
                                     ? duration_ns
                                     : static_cast<std::int64_t>(offset_ns_d);
  const std::optional<std::int64_t> from_ns =
      past_end ? std::nullopt : timeline_.timestamp_at(offset_ns);

  PlayProgress where{0.0, duration_s(), 0, 0, 1};
  auto next_progress = SteadyClock::now();
  auto wall_start = SteadyClock::now();
  // Where the pass is: the wall time since its start in play time, up to the next message.
  const auto report = [&](std::int64_t next_ns) {
    const auto now = SteadyClock::now();
    if (now < next_progress) return;
    next_progress = now + kProgressPeriod;
    const double elapsed_s = std::chrono::duration<double>(now - wall_start).count();
    where.position_s = std::min(static_cast<double>(next_ns) * 1e-9,
                                static_cast<double>(offset_ns) * 1e-9 + elapsed_s * options_.rate);
    where.published = stats.published;
    where.undecodable = stats.undecodable;
    if (progress) progress(where);
  };
  for (bool again = true; again && !stop();) {
    lateness_us.clear();
    publish_latched_before(from_ns, stats, warn);
    if (!from_ns) break;
    wall_start = SteadyClock::now();
    bool played_any = false;
    auto cursor = reader_->messages(*from_ns, played_ids_);
    while (auto message = cursor.next()) {
      played_any = true;
      const std::int64_t at_ns = timeline_.play_ns(message->timestamp_ns);
      const auto due = wall_start + wall_offset(at_ns - offset_ns, options_.rate);
      while (SteadyClock::now() < due) {
        if (stop()) return finish();
        report(at_ns);
        std::this_thread::sleep_until(std::min(due, SteadyClock::now() + kPollPeriod));
      }
      if (publish(*message, stats, warn)) {
        lateness_us.push_back(
            std::chrono::duration<double, std::micro>(SteadyClock::now() - due).count());
      }
      report(at_ns);
    }
    again = options_.loop && played_any;  // looping over nothing would spin
    if (again) ++where.pass;
  }
  where.position_s = duration_s();
  where.published = stats.published;
  where.undecodable = stats.undecodable;
  if (progress) progress(where);
  return finish();
}

}  // namespace icosa::recorder
