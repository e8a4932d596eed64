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

namespace icosa::components::recorder {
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

// Why a bag topic cannot be played as icosa's topic of its name; "" when it can.
std::string unplayable_reason(const BagTopic& topic, const runtime::TopicInfo* info) {
  if (info == nullptr) return "not an icosa topic";
  if (info->type_name != topic.type)
    return "icosa's " + topic.name + " is " + std::string(info->type_name);
  if (topic.serialization_format != "cdr") {
    return "serialized as '" + topic.serialization_format + "', not 'cdr'";
  }
  return "";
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
  check_options();
  // Every message row is checked here, before any DDS entity exists.
  const std::vector<PlayedTopic> chosen = choose_topics();
  timeline_ = BagTimeline::of(*reader_, timeline_.max_gap_ns());
  for (const auto& [topic, info] : chosen) {
    writers_.push_back(std::make_unique<RawTopicWriter>(participant, *info));
    played_.emplace(topic->id, Played{writers_.back().get(), topic->name});
    played_ids_.push_back(topic->id);
    if (info->qos == runtime::QosPreset::latched) latched_ids_.push_back(topic->id);
  }
}

void BagPlayer::check_options() const {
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
      throw BagError(bag_.string() + ": has no topic '" + name + "' (it has " +
                     bag_topic_names(*reader_) + ")");
    }
  }
  if (options_.clock && reader_->find_topic("clock") == nullptr) {
    throw BagError(bag_.string() + ": --clock: the bag has no recorded clock topic");
  }
}

std::vector<BagPlayer::PlayedTopic> BagPlayer::choose_topics() {
  std::vector<PlayedTopic> chosen;
  const BagSummary summary = reader_->summary();
  for (const auto& entry : summary.topics) {
    const BagTopic& topic = *reader_->find_topic(entry.topic.name);
    const bool named = std::find(options_.topics.begin(), options_.topics.end(), topic.name) !=
                       options_.topics.end();
    if (!options_.topics.empty() && !named) continue;
    if (topic.name == "clock" && !options_.clock) continue;
    const runtime::TopicInfo* info = runtime::find_topic(topic.name);
    const std::string reason = unplayable_reason(topic, info);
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
      throw BagError(bag_.string() + ": topic '" + topic.name + "' " + what);
    }
    skipped_.push_back({topic.name, topic.type, reason, entry.count});
  }
  if (chosen.empty() && !skipped_.empty()) {
    std::string what;
    for (const auto& skipped : skipped_) {
      what +=
          (what.empty() ? "" : "; ") + skipped.name + " (" + skipped.type + "): " + skipped.reason;
    }
    throw BagError(bag_.string() + ": nothing to play: " + what);
  }
  return chosen;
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

// Where a pass is, for `progress` every kProgressPeriod: the wall time since the pass's start
// in play time, up to the next message.
class BagPlayer::ProgressReport {
 public:
  ProgressReport(PlayProgress where, std::int64_t offset_ns, double rate,
                 const std::function<void(const PlayProgress&)>& progress)
      : where_(where), offset_ns_(offset_ns), rate_(rate), progress_(progress) {}

  void start_pass() { pass_start_ = SteadyClock::now(); }
  SteadyClock::time_point pass_start() const { return pass_start_; }
  void next_pass() { ++where_.pass; }

  void report(std::int64_t next_ns, const PlayStats& stats) {
    const auto now = SteadyClock::now();
    if (now < next_progress_) return;
    next_progress_ = now + kProgressPeriod;
    const double elapsed_s = std::chrono::duration<double>(now - pass_start_).count();
    where_.position_s = std::min(static_cast<double>(next_ns) * 1e-9,
                                 static_cast<double>(offset_ns_) * 1e-9 + elapsed_s * rate_);
    where_.published = stats.published;
    where_.undecodable = stats.undecodable;
    if (progress_) progress_(where_);
  }

  void report_end(double duration_s, const PlayStats& stats) {
    where_.position_s = duration_s;
    where_.published = stats.published;
    where_.undecodable = stats.undecodable;
    if (progress_) progress_(where_);
  }

 private:
  PlayProgress where_;
  std::int64_t offset_ns_;
  double rate_;
  const std::function<void(const PlayProgress&)>& progress_;
  SteadyClock::time_point next_progress_ = SteadyClock::now();
  SteadyClock::time_point pass_start_ = SteadyClock::now();
};

PlayStats BagPlayer::play(const std::function<bool()>& stop,
                          const std::function<void(const PlayProgress&)>& progress,
                          const std::function<void(const std::string&)>& warn) {
  PlayStats stats;
  if (played_ids_.empty() || !wait_for_discovery(stop)) return stats;
  std::vector<double> lateness_us;  // of this pass (a looping player must not grow)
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

  ProgressReport report(PlayProgress{0.0, duration_s(), 0, 0, 1}, offset_ns, options_.rate,
                        progress);
  for (bool again = true; again && !stop();) {
    lateness_us.clear();
    publish_latched_before(from_ns, stats, warn);
    if (!from_ns) break;
    const std::optional<bool> played_any =
        play_pass(*from_ns, offset_ns, stop, warn, report, stats, lateness_us);
    if (!played_any) return with_lateness(stats, lateness_us);  // stopped
    again = options_.loop && *played_any;                       // looping over nothing would spin
    if (again) report.next_pass();
  }
  report.report_end(duration_s(), stats);
  return with_lateness(stats, lateness_us);
}

bool BagPlayer::wait_for_discovery(const std::function<bool()>& stop) const {
  const auto delay_end =
      SteadyClock::now() + wall_offset(static_cast<std::int64_t>(options_.delay_s * 1e9), 1.0);
  while (SteadyClock::now() < delay_end) {
    if (stop()) return false;
    std::this_thread::sleep_until(std::min(delay_end, SteadyClock::now() + kPollPeriod));
  }
  return true;
}

std::optional<bool> BagPlayer::play_pass(std::int64_t from_ns, std::int64_t offset_ns,
                                         const std::function<bool()>& stop,
                                         const std::function<void(const std::string&)>& warn,
                                         ProgressReport& report, PlayStats& stats,
                                         std::vector<double>& lateness_us) {
  report.start_pass();
  bool played_any = false;
  auto cursor = reader_->messages(from_ns, played_ids_);
  while (auto message = cursor.next()) {
    played_any = true;
    const std::int64_t at_ns = timeline_.play_ns(message->timestamp_ns);
    const auto due = report.pass_start() + wall_offset(at_ns - offset_ns, options_.rate);
    while (SteadyClock::now() < due) {
      if (stop()) return std::nullopt;
      report.report(at_ns, stats);
      std::this_thread::sleep_until(std::min(due, SteadyClock::now() + kPollPeriod));
    }
    if (publish(*message, stats, warn)) {
      lateness_us.push_back(
          std::chrono::duration<double, std::micro>(SteadyClock::now() - due).count());
    }
    report.report(at_ns, stats);
  }
  return played_any;
}

PlayStats BagPlayer::with_lateness(PlayStats stats, std::vector<double>& lateness_us) {
  stats.lateness_max_us =
      lateness_us.empty() ? 0.0 : *std::max_element(lateness_us.begin(), lateness_us.end());
  stats.lateness_p99_us = percentile(lateness_us, 0.99);
  stats.lateness_median_us = percentile(lateness_us, 0.5);
  return stats;
}

}  // namespace icosa::components::recorder
