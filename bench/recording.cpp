// Recorder throughput and player timing (issue 14). Throughput: a child process publishes
// ground_truth and muscle_state for N robots at a rate; the parent records both topics into a
// bag, or (the baseline, alternating) only counts them with the same raw readers. Loss is
// published minus received. Timing: the first rate's bag is played back in this process while
// a second recorder records it; every sample's time from the bag's start is compared with the
// recorded one, and the player's own lateness is reported. Results: docs/benchmarks.md.

#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <chrono>
#include <cmath>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <filesystem>
#include <fstream>
#include <map>
#include <thread>

#include "bench/bench_support.hpp"
#include "components/recorder/bag_player.hpp"
#include "components/recorder/bag_reader.hpp"
#include "components/recorder/raw_topic_reader.hpp"
#include "components/recorder/topic_recorder.hpp"
#include "components/runtime/dds_qos.hpp"

namespace {

namespace dds = eprosima::fastdds::dds;
using namespace icosa;

struct Options {
  int robots = 24;
  std::vector<double> rates_hz{100, 200, 400};
  double seconds = 5.0;
  int domain = 198;
  std::string out;
  std::string work_dir = "runs/bench_recording";
  // Child mode: publish and write the count to this file.
  std::string publish_count_file;
  double publish_rate_hz = 0.0;
};

components::runtime::ParticipantConfig participant_config(const Options& options) {
  components::runtime::ParticipantConfig config;
  config.domain_id = options.domain;
  config.name = "bench_recording";
  return config;
}

int matched(dds::DataWriter* writer) {
  dds::PublicationMatchedStatus status;
  writer->get_publication_matched_status(status);
  return status.current_count;
}

// The child: ground_truth and muscle_state of every robot at the rate, for the duration.
int publish(const Options& options) {
  auto participant = components::runtime::Participant::get_or_create(participant_config(options));
  auto* states = participant->publisher()->create_datawriter(
      participant->topic(components::runtime::topics::ground_truth),
      components::runtime::writer_qos(components::runtime::QosPreset::sensor_data));
  auto* muscles = participant->publisher()->create_datawriter(
      participant->topic(components::runtime::topics::muscle_state),
      components::runtime::writer_qos(components::runtime::QosPreset::sensor_data));
  for (int i = 0; i < 500 && (matched(states) == 0 || matched(muscles) == 0); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // discovery settles
  const auto steps = static_cast<long>(options.seconds * options.publish_rate_hz);
  const auto period = std::chrono::duration<double>(1.0 / options.publish_rate_hz);
  const auto start = std::chrono::steady_clock::now();
  std::uint64_t count = 0;
  msg::GroundTruth state;
  msg::MuscleState muscle;
  for (long step = 0; step < steps; ++step) {
    std::this_thread::sleep_until(
        start + std::chrono::duration_cast<std::chrono::nanoseconds>(period * step));
    for (int robot = 0; robot < options.robots; ++robot) {
      state.robot_id(static_cast<std::uint32_t>(robot));
      state.body_pose().position_m().x(step * 1e-3);
      muscle.robot_id(static_cast<std::uint32_t>(robot));
      muscle.tensions_n()[step % 24] = static_cast<double>(step);
      count += states->write(&state) ? 1 : 0;
      count += muscles->write(&muscle) ? 1 : 0;
    }
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // let the last samples go out
  std::ofstream(options.publish_count_file) << count;
  return 0;
}

struct Run {
  std::uint64_t published = 0, received = 0;
  double lost_fraction() const {
    return published == 0 ? 0.0
                          : 1.0 - static_cast<double>(received) / static_cast<double>(published);
  }
};

std::uint64_t read_count(const std::string& file) {
  std::uint64_t count = 0;
  std::ifstream(file) >> count;
  return count;
}

// One child publishing at `rate_hz` while `receive` runs; the counts of both sides.
Run run_against_publisher(const Options& options, double rate_hz,
                          const std::function<std::uint64_t()>& received) {
  const std::string count_file = options.work_dir + "/published.txt";
  std::filesystem::remove(count_file);
  bench::SelfProcess child({"bench_recording", "--publish-count-file", count_file, "--publish-rate",
                            fmt::format("{}", rate_hz), "--robots", std::to_string(options.robots),
                            "--seconds", fmt::format("{}", options.seconds), "--domain",
                            std::to_string(options.domain)});
  while (child.alive()) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  return Run{read_count(count_file), received()};
}

const std::vector<const components::runtime::TopicInfo*>& recorded_topics() {
  static const std::vector<const components::runtime::TopicInfo*> topics{
      components::runtime::find_topic("ground_truth"),
      components::runtime::find_topic("muscle_state")};
  return topics;
}

std::uint64_t total(const components::recorder::TopicRecorder& r) {
  std::uint64_t sum = 0;
  for (const auto& count : r.counts()) sum += count.samples;
  return sum;
}

// Per topic, each sample's time from the bag's first sample [ms].
std::map<std::string, std::vector<double>> relative_times(const std::filesystem::path& bag) {
  components::recorder::BagReader reader(bag);
  std::map<std::int64_t, std::string> names;
  for (const auto& topic : reader.topics()) names[topic.id] = topic.name;
  std::map<std::string, std::vector<double>> times;
  auto cursor = reader.messages();
  std::int64_t first = -1;
  while (auto message = cursor.next()) {
    if (first < 0) first = message->timestamp_ns;
    times[names[message->topic_id]].push_back((message->timestamp_ns - first) * 1e-6);
  }
  return times;
}

int measure(const Options& options) {
  bench::check_out_folder(options.out);
  std::filesystem::create_directories(options.work_dir);
  auto participant = components::runtime::Participant::get_or_create(participant_config(options));
  nlohmann::json throughput = nlohmann::json::array();
  std::filesystem::path first_bag;
  for (const double rate : options.rates_hz) {
    // Baseline: the same raw readers, counting only.
    std::atomic<std::uint64_t> counted{0};
    Run baseline;
    {
      std::vector<std::unique_ptr<components::recorder::RawTopicReader>> readers;
      for (const auto* topic : recorded_topics()) {
        readers.push_back(std::make_unique<components::recorder::RawTopicReader>(
            *participant, *topic, [&](std::int64_t, std::span<const std::uint8_t>) { ++counted; }));
      }
      baseline = run_against_publisher(options, rate, [&] { return counted.load(); });
    }
    const auto bag = std::filesystem::path(options.work_dir) / fmt::format("rate_{}.db3", rate);
    if (first_bag.empty()) first_bag = bag;
    Run recorded;
    std::uint64_t written = 0;
    {
      components::recorder::TopicRecorder recorder(*participant, recorded_topics(), bag, true);
      recorded = run_against_publisher(options, rate, [&] { return total(recorder); });
      recorder.stop();
      written = recorder.samples_written();
    }
    const double offered = 2.0 * options.robots * rate;
    fmt::print(stderr,
               "rate {} Hz x {} robots x 2 topics ({:.0f} samples/s): counter lost {:.4f} %, "
               "recorder lost {:.4f} % ({} of {} written)\n",
               rate, options.robots, offered, 100 * baseline.lost_fraction(),
               100 * recorded.lost_fraction(), written, recorded.published);
    throughput.push_back(
        {{"rate_hz", rate},
         {"offered_samples_per_s", offered},
         {"counter_published", baseline.published},
         {"counter_received", baseline.received},
         {"counter_lost_fraction", baseline.lost_fraction()},
         {"recorder_published", recorded.published},
         {"recorder_received", recorded.received},
         {"recorder_written", written},
         {"recorder_lost_fraction", recorded.lost_fraction()},
         {"recorded_samples_per_s", static_cast<double>(written) / options.seconds}});
  }

  // Timing: play the first bag here while a second recorder records it.
  const auto replay_bag = std::filesystem::path(options.work_dir) / "replay.db3";
  components::recorder::PlayStats stats;
  {
    components::recorder::TopicRecorder recorder(*participant, recorded_topics(), replay_bag, true);
    components::recorder::PlayOptions play;
    play.delay_s = 1.0;
    components::recorder::BagPlayer player(*participant, first_bag, play);
    stats = player.play([] { return false; }, nullptr);
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
  }
  const auto recorded_times = relative_times(first_bag),
             replayed_times = relative_times(replay_bag);
  std::vector<double> errors_ms;
  for (const auto& [topic, times] : recorded_times) {
    const auto& again = replayed_times.at(topic);
    for (std::size_t i = 0; i < std::min(times.size(), again.size()); ++i) {
      errors_ms.push_back(std::abs(again[i] - times[i]));
    }
  }
  const bench::Summary error = bench::summarize(errors_ms);
  fmt::print(stderr,
             "replay of {} samples: timing error median {:.3f} ms, p99 {:.3f} ms, max {:.3f} ms; "
             "player lateness median {:.0f} us, p99 {:.0f} us\n",
             stats.published, error.median, error.p99, error.max, stats.lateness_median_us,
             stats.lateness_p99_us);
  if (!options.out.empty()) {
    bench::write_report(
        options.out, "bench_recording",
        {{"robots", options.robots}, {"rates_hz", options.rates_hz}, {"seconds", options.seconds}},
        {{"throughput", throughput},
         {"replay",
          {{"bag", first_bag.string()},
           {"published", stats.published},
           {"timing_error", bench::to_json(error, "_ms")},
           {"player_lateness_median_us", stats.lateness_median_us},
           {"player_lateness_p99_us", stats.lateness_p99_us},
           {"player_lateness_max_us", stats.lateness_max_us}}}});
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  CLI::App app{
      "Recorder throughput (samples/s without loss, against a counting reader) and "
      "player timing error (a replay recorded again)"};
  app.add_option("--robots", options.robots, "Robots publishing ground_truth and muscle_state")
      ->capture_default_str();
  app.add_option("--rates", options.rates_hz, "Publishing rates per robot [Hz]")
      ->capture_default_str();
  app.add_option("--seconds", options.seconds, "Publishing time per run")->capture_default_str();
  app.add_option("--domain", options.domain, "DDS domain id")->capture_default_str();
  app.add_option("--work-dir", options.work_dir, "Where the bags go")->capture_default_str();
  app.add_option("--out", options.out, "Also write the results to this JSON file");
  app.add_option("--publish-count-file", options.publish_count_file)->group("");
  app.add_option("--publish-rate", options.publish_rate_hz)->group("");
  CLI11_PARSE(app, argc, argv);
  return icosa::bench::run_guarded(
      [&] { return options.publish_count_file.empty() ? measure(options) : publish(options); });
}
