// Record, then play while recording again: the second bag holds the same samples byte for
// byte, with the same relative timing within kTimingToleranceMs. Real Fast DDS, one process.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <filesystem>
#include <map>
#include <thread>

#include "components/recorder/bag_player.hpp"
#include "components/recorder/bag_reader.hpp"
#include "components/recorder/bag_writer.hpp"
#include "components/recorder/raw_sample_codec.hpp"
#include "components/recorder/raw_topic_reader.hpp"
#include "components/recorder/topic_recorder.hpp"
#include "components/runtime/dds_qos.hpp"
#include "components/runtime/participant.hpp"
#include "tests/support/test_support.hpp"

namespace icosa::components::recorder {
namespace {
namespace dds = eprosima::fastdds::dds;

// Sleep jitter on a loaded 2-core machine: every replayed sample lies within this of its
// recorded time, measured from the bag's first sample.
constexpr double kTimingToleranceMs = 25.0;

std::vector<const runtime::TopicInfo*> recorded_topics() {
  return {runtime::find_topic("ground_truth"), runtime::find_topic("muscle_command"),
          runtime::find_topic("poi_set")};
}

template <class Message>
dds::DataWriter* source_writer(runtime::Participant& participant,
                               const runtime::TopicSpec<Message>& spec) {
  return participant.publisher()->create_datawriter(participant.topic(spec),
                                                    runtime::writer_qos(spec.qos));
}

int matched(dds::DataWriter* writer) {
  dds::PublicationMatchedStatus status;
  writer->get_publication_matched_status(status);
  return status.current_count;
}

struct Recorded {
  std::map<std::string, std::vector<std::vector<std::uint8_t>>> data;
  std::map<std::string, std::vector<double>> relative_ms;  // from the bag's first sample
};

Recorded read_bag(const std::filesystem::path& file) {
  BagReader reader(file);
  std::map<std::int64_t, std::string> names;
  for (const auto& topic : reader.topics()) names[topic.id] = topic.name;
  Recorded out;
  auto cursor = reader.messages();
  std::int64_t first = -1;
  while (auto message = cursor.next()) {
    if (first < 0) first = message->timestamp_ns;
    out.data[names[message->topic_id]].push_back(message->data);
    out.relative_ms[names[message->topic_id]].push_back((message->timestamp_ns - first) * 1e-6);
  }
  return out;
}

std::uint64_t total(const TopicRecorder& recorder) {
  std::uint64_t sum = 0;
  for (const auto& count : recorder.counts()) sum += count.samples;
  return sum;
}

TEST(RecordPlay, ReplayReproducesEverySampleByteForByteWithItsTiming) {
  auto participant = testing::test_participant();
  const auto dir =
      std::filesystem::temp_directory_path() / ("icosa_record_play_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  const auto first_bag = dir / "first.db3", second_bag = dir / "second.db3";

  auto* states = source_writer(*participant, runtime::topics::ground_truth);
  auto* commands = source_writer(*participant, runtime::topics::muscle_command);
  auto* pois = source_writer(*participant, runtime::topics::poi_set);
  std::uint64_t published = 0;
  {
    TopicRecorder recorder(*participant, recorded_topics(), first_bag);
    ASSERT_TRUE(testing::wait_until(
        [&] { return matched(states) > 0 && matched(commands) > 0 && matched(pois) > 0; }));
    msg::PoiSet poi_set;
    poi_set.observation_radius_m(4.0);
    for (std::uint32_t i = 0; i < 5; ++i) {
      msg::Poi poi;
      poi.poi_id(i);
      poi.position_m().x(i * 1.5);
      poi.value(1.0 + i);
      poi_set.pois().push_back(poi);
    }
    pois->write(&poi_set);
    ++published;
    // 1.5 s at 100 Hz: three robots' states, and a command every 50 ms.
    const auto start = std::chrono::steady_clock::now();
    for (int step = 0; step < 150; ++step) {
      std::this_thread::sleep_until(start + std::chrono::milliseconds(10 * step));
      for (std::uint32_t robot = 0; robot < 3; ++robot) {
        msg::GroundTruth state;
        state.robot_id(robot);
        state.stamp().sec(step / 100);
        state.stamp().nanosec(static_cast<std::uint32_t>((step % 100) * 10000000));
        state.body_pose().position_m().x(std::sin(step * 0.1) + robot);
        state.rod_end_in_contact()[step % 12] = true;
        state.base_face(static_cast<std::int16_t>(step % 20));
        states->write(&state);
        ++published;
      }
      if (step % 5 == 0) {
        msg::MuscleCommand command;
        command.robot_id(step % 3);
        command.target_rest_lengths_m()[step % 24] = 0.5 + step * 0.001;
        commands->write(&command);
        ++published;
      }
    }
    ASSERT_TRUE(testing::wait_until([&] { return total(recorder) == published; }))
        << total(recorder) << " of " << published;
  }
  // The sources go before the second recording: the latched POIs would reach it otherwise.
  participant->publisher()->delete_datawriter(states);
  participant->publisher()->delete_datawriter(commands);
  participant->publisher()->delete_datawriter(pois);

  PlayStats stats;
  {
    TopicRecorder recorder(*participant, recorded_topics(), second_bag);
    PlayOptions options;
    options.delay_s = 1.0;
    BagPlayer player(*participant, first_bag, options);
    stats = player.play([] { return false; }, nullptr);
    EXPECT_EQ(stats.published, published);
    ASSERT_TRUE(testing::wait_until([&] { return total(recorder) == published; }))
        << total(recorder) << " of " << published;
  }
  const Recorded first = read_bag(first_bag), second = read_bag(second_bag);
  ASSERT_EQ(first.data.size(), 3u);
  double worst_ms = 0.0;
  for (const auto& [topic, samples] : first.data) {
    ASSERT_EQ(second.data.at(topic).size(), samples.size()) << topic;
    for (std::size_t i = 0; i < samples.size(); ++i) {
      ASSERT_EQ(second.data.at(topic)[i], samples[i]) << topic << " sample " << i;
      worst_ms = std::max(
          worst_ms, std::abs(second.relative_ms.at(topic)[i] - first.relative_ms.at(topic)[i]));
    }
  }
  EXPECT_LT(worst_ms, kTimingToleranceMs);
  std::cout << "replayed " << published << " samples; worst timing difference " << worst_ms
            << " ms; player lateness median " << stats.lateness_median_us << " us\n";
  std::filesystem::remove_all(dir);
}

// A bag written directly: every 100 ms for 2 s a clock and a ground_truth; the POIs at the start.
std::filesystem::path write_timeline_bag(const std::filesystem::path& file) {
  BagWriter bag(file, true);
  const auto codec = [](const char* topic) {
    return std::make_unique<RawSampleCodec>(*runtime::find_topic(topic));
  };
  auto clock_codec = codec("clock"), state_codec = codec("ground_truth"),
       poi_codec = codec("poi_set");
  const auto clock_id = bag.add_topic({0, "clock", "icosa::msg::Clock", "cdr", ""});
  const auto state_id = bag.add_topic({0, "ground_truth", "icosa::msg::GroundTruth", "cdr", ""});
  const auto poi_id = bag.add_topic({0, "poi_set", "icosa::msg::PoiSet", "cdr", ""});
  const std::int64_t start = receive_time_ns();
  msg::PoiSet pois;
  pois.observation_radius_m(3.0);
  bag.write(poi_id, start, poi_codec->serialize(&pois));
  for (int i = 0; i <= 20; ++i) {
    msg::Clock clock;
    clock.sim_time().sec(i);
    msg::GroundTruth state;
    state.robot_id(1);
    state.base_face(static_cast<std::int16_t>(i));
    bag.write(clock_id, start + i * 100'000'000LL, clock_codec->serialize(&clock));
    bag.write(state_id, start + i * 100'000'000LL, state_codec->serialize(&state));
  }
  return file;
}

TEST(RecordPlay, RateOffsetAndClockShapeWhatIsPlayed) {
  auto participant = testing::test_participant();
  const auto dir =
      std::filesystem::temp_directory_path() / ("icosa_play_options_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  const auto bag = write_timeline_bag(dir / "timeline.db3");
  const std::vector<const runtime::TopicInfo*> topics{runtime::find_topic("clock"),
                                                      runtime::find_topic("ground_truth"),
                                                      runtime::find_topic("poi_set")};
  const auto replay = [&](PlayOptions options, const std::string& name) {
    {
      TopicRecorder recorder(*participant, topics, dir / name);
      options.delay_s = 1.0;
      BagPlayer player(*participant, bag, options);
      const auto stats = player.play([] { return false; }, nullptr);
      EXPECT_TRUE(testing::wait_until([&] { return total(recorder) == stats.published; }))
          << total(recorder) << " of " << stats.published;
    }
    return read_bag(dir / name);
  };
  PlayOptions offset_and_rate;
  offset_and_rate.start_offset_s = 1.0;
  offset_and_rate.rate = 2.0;
  const Recorded fast = replay(offset_and_rate, "fast.db3");
  // From 1.0 s on: 11 states; the POIs (latched, before the offset) still go out; no clock.
  ASSERT_EQ(fast.data.count("ground_truth"), 1u);
  EXPECT_EQ(fast.data.at("ground_truth").size(), 11u);
  EXPECT_EQ(fast.data.at("poi_set").size(), 1u);
  EXPECT_EQ(fast.data.count("clock"), 0u);
  // The second of bag time from 1.0 s to 2.0 s plays in half a second.
  const auto& times = fast.relative_ms.at("ground_truth");
  EXPECT_NEAR(times.back() - times.front(), 500.0, kTimingToleranceMs);
  EXPECT_NEAR(times[1] - times[0], 50.0, kTimingToleranceMs);

  PlayOptions with_clock;
  with_clock.clock = true;
  with_clock.topics = {"clock"};
  const Recorded clocks = replay(with_clock, "clock.db3");
  ASSERT_EQ(clocks.data.count("clock"), 1u);
  EXPECT_EQ(clocks.data.at("clock").size(), 21u);
  EXPECT_EQ(clocks.data.count("ground_truth"), 0u);
  std::filesystem::remove_all(dir);
}

TEST(RecordPlay, PlaysInTimeOrderShortensLongGapsAndCountsWhatDoesNotDecode) {
  auto participant = testing::test_participant();
  const auto dir =
      std::filesystem::temp_directory_path() / ("icosa_play_jumpy_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  const auto bag = dir / "jumpy.db3";
  RawSampleCodec codec(*runtime::find_topic("ground_truth"));
  const auto state = [&](int face) {
    msg::GroundTruth sample;
    sample.robot_id(1);
    sample.base_face(static_cast<std::int16_t>(face));
    const auto bytes = codec.serialize(&sample);
    return std::vector<std::uint8_t>(bytes.begin(), bytes.end());
  };
  constexpr std::int64_t kMs = 1'000'000, kHour = 3'600'000 * kMs;
  const std::int64_t start = receive_time_ns();
  {
    BagWriter writer(bag, true);
    const auto id = writer.add_topic({0, "ground_truth", "icosa::msg::GroundTruth", "cdr", ""});
    // Faces 0..5 every 50 ms, stored out of order; 6 and 7 an hour later; two truncated samples.
    for (const int face : {3, 0, 5, 1, 4, 2})
      writer.write(id, start + face * 50 * kMs, state(face));
    writer.write(id, start + kHour + 50 * kMs, state(7));
    writer.write(id, start + kHour, state(6));
    const auto good = state(9);
    const std::vector<std::uint8_t> truncated(good.begin(), good.begin() + 8);
    writer.write(id, start + 10 * kMs, truncated);
    writer.write(id, start + kHour + 10 * kMs, truncated);
  }
  std::vector<std::string> warnings;
  PlayStats stats;
  {
    TopicRecorder recorder(*participant, {runtime::find_topic("ground_truth")}, dir / "replay.db3");
    PlayOptions options;
    options.delay_s = 1.0;
    options.max_gap_s = 0.3;
    BagPlayer player(*participant, bag, options);
    // 250 ms, the hour played as 300 ms, 50 ms.
    EXPECT_NEAR(player.duration_s(), 0.6, 1e-9);
    ASSERT_EQ(player.timeline().gaps().size(), 1u);
    EXPECT_EQ(player.timeline().gaps()[0].timestamp_ns, start + kHour);
    stats = player.play([] { return false; }, nullptr,
                        [&](const std::string& line) { warnings.push_back(line); });
    EXPECT_EQ(stats.published, 8u);
    EXPECT_TRUE(testing::wait_until([&] { return total(recorder) == stats.published; }))
        << total(recorder) << " of " << stats.published;
  }
  EXPECT_EQ(stats.undecodable, 2u);
  EXPECT_EQ(stats.undecodable_by_topic,
            (std::map<std::string, std::uint64_t>{{"ground_truth", 2}}));
  ASSERT_EQ(warnings.size(), 1u);  // once per topic
  EXPECT_NE(warnings[0].find(bag.string() + ": a ground_truth sample at "), std::string::npos)
      << warnings[0];
  EXPECT_NE(warnings[0].find("(8 bytes) does not decode as icosa::msg::GroundTruth"),
            std::string::npos)
      << warnings[0];

  const Recorded replay = read_bag(dir / "replay.db3");
  ASSERT_EQ(replay.data.at("ground_truth").size(), 8u);
  std::vector<int> faces;
  for (const auto& bytes : replay.data.at("ground_truth")) {
    msg::GroundTruth sample;
    ASSERT_TRUE(codec.deserialize(bytes, &sample));
    faces.push_back(sample.base_face());
  }
  EXPECT_EQ(faces, (std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7}));  // time order, not row order
  const auto& times = replay.relative_ms.at("ground_truth");
  EXPECT_NEAR(times[1] - times[0], 50.0, kTimingToleranceMs);
  EXPECT_NEAR(times[6] - times[5], 300.0, kTimingToleranceMs);  // the hour, shortened
  EXPECT_NEAR(times[7] - times[6], 50.0, kTimingToleranceMs);
  std::filesystem::remove_all(dir);
}

TEST(RecordPlay, PlayerRefusesTopicsTheBagLacks) {
  auto participant = testing::test_participant();
  const auto bag = std::filesystem::temp_directory_path() /
                   ("icosa_play_refuse_" + std::to_string(::getpid()) + ".db3");
  std::filesystem::remove(bag);
  { TopicRecorder recorder(*participant, {runtime::find_topic("goal")}, bag); }
  PlayOptions options;
  options.topics = {"ground_truth"};
  try {
    BagPlayer player(*participant, bag, options);
    FAIL() << "no error";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("has no topic 'ground_truth' (it has goal)"),
              std::string::npos)
        << error.what();
  }
  options.topics = {};
  options.clock = true;
  EXPECT_THROW(BagPlayer(*participant, bag, options), std::runtime_error);
  std::filesystem::remove(bag);
}

}  // namespace
}  // namespace icosa::components::recorder
