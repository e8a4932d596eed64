// `icosa view`'s server with a real WebSocket client (Boost.Beast): the Foxglove handshake,
// advertise, subscribe and a foxglove.SceneUpdate of a robot published on DDS; the page over
// HTTP; a bag's playback and seek.
#include <gtest/gtest.h>
#include <unistd.h>

#include <boost/asio/connect.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <filesystem>
#include <limits>
#include <thread>

#include "components/recorder/bag_writer.hpp"
#include "components/recorder/raw_sample_codec.hpp"
#include "components/runtime/dds_qos.hpp"
#include "components/runtime/participant.hpp"
#include "components/viewer/viewer_service.hpp"
#include "tests/components/viewer/foxglove_client.hpp"
#include "tests/support/test_support.hpp"

namespace icosa::components::viewer {
namespace {

std::filesystem::path web_root() {
  return std::filesystem::path(ICOSA_SOURCE_DIR) / "components/viewer/web";
}

ViewerOptions options_for(std::optional<std::filesystem::path> bag = std::nullopt) {
  ViewerOptions options;
  options.server.port = 0;
  options.server.web_root = web_root();
  options.bag = std::move(bag);
  return options;
}

msg::GroundTruth robot(std::uint32_t id, double x) {
  msg::GroundTruth state;
  state.robot_id(id);
  for (int n = 0; n < 12; ++n) {
    state.rod_end_positions_m()[n].x(x + n * 0.1);
    state.rod_end_positions_m()[n].z(0.5);
  }
  state.body_pose().position_m().x(x);
  return state;
}

std::uint32_t channel_of(const nlohmann::json& advertise, const std::string& topic) {
  for (const auto& channel : advertise["channels"]) {
    if (channel["topic"] == topic) return channel["id"].get<std::uint32_t>();
  }
  ADD_FAILURE() << "no channel " << topic << " in " << advertise.dump();
  return 0;
}

TEST(ViewerService, SpeaksFoxgloveAndSendsTheSceneOfLiveRobots) {
  auto participant = testing::test_participant();
  auto* writer = participant->publisher()->create_datawriter(
      participant->topic(runtime::topics::ground_truth),
      runtime::writer_qos(runtime::QosPreset::sensor_data));
  ViewerService service(options_for(), participant);
  FoxgloveClient client(service.port());
  EXPECT_EQ(client.subprotocol(), "foxglove.websocket.v1");
  const auto info = client.read_op();
  EXPECT_EQ(info["op"], "serverInfo");
  EXPECT_EQ(info["supportedEncodings"], nlohmann::json::array({"json"}));
  const auto advertise = client.read_op();
  ASSERT_EQ(advertise["op"], "advertise");
  const std::uint32_t scene = channel_of(advertise, "/scene");
  for (const auto& channel : advertise["channels"]) {
    if (channel["id"] == scene) {
      EXPECT_EQ(channel["schemaName"], "foxglove.SceneUpdate");
      EXPECT_EQ(channel["encoding"], "json");
    }
  }
  client.send({{"op", "subscribe"}, {"subscriptions", {{{"id", 42}, {"channelId", scene}}}}});
  std::atomic<bool> publishing{true};
  std::thread publisher([&] {
    for (int i = 0; publishing; ++i) {
      auto state = robot(3, i * 0.01);
      writer->write(&state);
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  });
  nlohmann::json robot_entity;
  const bool got = client.read_message_until(42, [&](const nlohmann::json& update) {
    for (const auto& entity : update["entities"]) {
      if (entity["id"] == "robot/3") robot_entity = entity;
    }
    return !robot_entity.is_null();
  });
  publishing = false;
  publisher.join();
  ASSERT_TRUE(got);
  EXPECT_EQ(robot_entity["cylinders"].size(), 6u);
  EXPECT_EQ(robot_entity["frame_id"], "world");
  participant->publisher()->delete_datawriter(writer);
}

TEST(ViewerService, ServesThePageAndThreeJsButNothingOutsideIt) {
  ViewerService service(options_for(), testing::test_participant());
  const auto get = [&](const std::string& target) { return http_get(service.port(), target); };
  const auto page = get("/");
  EXPECT_EQ(page.result(), http::status::ok);
  EXPECT_NE(page.body().find("three"), std::string::npos);  // its import map
  EXPECT_EQ(page[http::field::content_type], "text/html; charset=utf-8");
  const auto three = get("/vendor/three/build/three.module.js");
  EXPECT_EQ(three.result(), http::status::ok);
  EXPECT_GT(three.body().size(), 100000u);
  EXPECT_EQ(get("/../CMakeLists.txt").result(), http::status::not_found);
  EXPECT_EQ(get("/no_such_file.js").result(), http::status::not_found);
}

// A bag of 20 s of one robot moving along x (1 m/s) at 10 Hz, and optionally one more sample
// stamped `stray_ns`.
void write_robot_bag(const std::filesystem::path& bag,
                     std::optional<std::int64_t> stray_ns = std::nullopt) {
  recorder::BagWriter writer(bag, true);
  const auto* info = runtime::find_topic("ground_truth");
  const auto id = writer.add_topic({0, "ground_truth", std::string(info->type_name), "cdr", ""});
  recorder::RawSampleCodec codec(*info);
  for (int i = 0; i <= 200; ++i) {
    auto state = robot(5, i * 0.1);
    writer.write(id, 1'000'000'000'000 + i * 100'000'000LL, codec.serialize(&state));
  }
  if (stray_ns) {
    auto stray = robot(5, 99.0);
    writer.write(id, *stray_ns, codec.serialize(&stray));
  }
}

// A stray message a century after the rest: the bag plays in play time (the gap as 10 s), so
// its duration is 20 s + 10 s, not a century, and a seek past the end is clamped.
TEST(ViewerService, ABagWithAStrayTimestampPlaysInPlayTime) {
  const auto bag = std::filesystem::temp_directory_path() /
                   ("icosa_view_stray_" + std::to_string(::getpid()) + ".db3");
  write_robot_bag(bag, std::numeric_limits<std::int64_t>::max());
  ViewerService service(options_for(bag), nullptr);
  FoxgloveClient client(service.port());
  client.read_op();
  const std::uint32_t playback = channel_of(client.read_op(), "/icosa/playback");
  client.send({{"op", "subscribe"}, {"subscriptions", {{{"id", 1}, {"channelId", playback}}}}});
  ASSERT_TRUE(client.read_message_until(1, [](const nlohmann::json& status) {
    return status["mode"] == "bag" && std::abs(status["duration_s"].get<double>() - 30.0) < 1e-6;
  }));
  client.send({{"op", "icosa.seek"}, {"position_s", 1e300}});
  ASSERT_TRUE(client.read_message_until(1, [](const nlohmann::json& status) {
    return status["position_s"].get<double>() <= 30.0 + 1e-6 &&
           status["position_s"].get<double>() >= 29.0;
  }));
  EXPECT_EQ(service.clients(), 1u);
  std::filesystem::remove(bag);
}

TEST(ViewerService, PlaysABagAndSeeksInIt) {
  const auto bag = std::filesystem::temp_directory_path() /
                   ("icosa_view_bag_" + std::to_string(::getpid()) + ".db3");
  write_robot_bag(bag);
  ViewerService service(options_for(bag), nullptr);
  FoxgloveClient client(service.port());
  client.read_op();
  const auto advertise = client.read_op();
  const std::uint32_t playback = channel_of(advertise, "/icosa/playback");
  const std::uint32_t metrics = channel_of(advertise, "/icosa/metrics");
  client.send({{"op", "subscribe"},
               {"subscriptions",
                {{{"id", 1}, {"channelId", playback}}, {{"id", 2}, {"channelId", metrics}}}}});
  ASSERT_TRUE(client.read_message_until(1, [](const nlohmann::json& status) {
    return status["mode"] == "bag" && std::abs(status["duration_s"].get<double>() - 20.0) < 1e-6;
  }));
  client.send({{"op", "icosa.seek"}, {"position_s", 15.0}});
  // After the seek the robot stands near x = 15 (at 1 m/s, a little later while it plays on).
  double x = -1;
  ASSERT_TRUE(client.read_message_until(2,
                                        [&](const nlohmann::json& m) {
                                          if (m["robots"].empty()) return false;
                                          x = m["robots"][0]["x_m"].get<double>();
                                          return x >= 14.9;
                                        }))
      << "robot at x = " << x;
  EXPECT_LT(x, 17.0);
  client.send({{"op", "icosa.pause"}});
  ASSERT_TRUE(client.read_message_until(
      1, [](const nlohmann::json& status) { return status["playing"] == false; }));
  std::filesystem::remove(bag);
}

}  // namespace
}  // namespace icosa::components::viewer
