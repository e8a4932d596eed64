// Frame rate of the viewer page in headless Chromium (SwiftShader WebGL, no GPU) with N robots
// against one robot (the baseline, alternating in the same run). Each round writes a bag of
// robots rolling on a field (world_map, ground_truth and muscle_state at 20 Hz), serves it with
// `icosa view --bag`, opens the page and counts frames over a real-time window through the
// DevTools protocol. Results: docs/benchmarks.md.

#include <fmt/core.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <thread>

#include "bench/bench_support.hpp"
#include "components/recorder/bag_writer.hpp"
#include "components/recorder/raw_sample_codec.hpp"
#include "components/runtime/topics.hpp"
#include "tests/support/headless_chromium.hpp"

namespace {

using namespace icosa;

struct Options {
  int robots = 24;
  int rounds = 2;
  double settle_s = 5.0;
  double measure_s = 10.0;
  std::string work_dir = "runs/bench_viewer_fps";
  std::string out;
};

// A six-bar tensegrity: rods along x, y and z in pairs, cables between the nearest ends.
struct Shape {
  std::array<std::array<double, 3>, 12> nodes;
  std::array<std::pair<int, int>, 24> cables;
};

Shape six_bar() {
  Shape shape;
  const double half = 0.85, offset = 0.42;
  for (int axis = 0; axis < 3; ++axis) {
    for (int side = 0; side < 2; ++side) {
      for (int end = 0; end < 2; ++end) {
        std::array<double, 3> p{0, 0, 0};
        p[axis] = end == 0 ? -half : half;
        p[(axis + 1) % 3] = side == 0 ? -offset : offset;
        shape.nodes[axis * 4 + side * 2 + end] = p;
      }
    }
  }
  std::vector<std::tuple<double, int, int>> pairs;
  for (int a = 0; a < 12; ++a) {
    for (int b = a + 1; b < 12; ++b) {
      if (a / 2 == b / 2) continue;  // the two ends of one rod
      double d = 0;
      for (int k = 0; k < 3; ++k) d += std::pow(shape.nodes[a][k] - shape.nodes[b][k], 2);
      pairs.emplace_back(d, a, b);
    }
  }
  std::sort(pairs.begin(), pairs.end());
  for (int c = 0; c < 24; ++c) shape.cables[c] = {std::get<1>(pairs[c]), std::get<2>(pairs[c])};
  return shape;
}

components::recorder::RawSampleCodec codec_for(const char* topic) {
  return components::recorder::RawSampleCodec(*components::runtime::find_topic(topic));
}

// 60 s of `robots` robots on a grid, each rolling along x and turning about y.
void write_bag(const std::filesystem::path& file, int robots) {
  components::recorder::BagWriter bag(file, true);
  const auto map_id = bag.add_topic({0, "world_map", "icosa::msg::WorldMap", "cdr", ""});
  const auto state_id = bag.add_topic({0, "ground_truth", "icosa::msg::GroundTruth", "cdr", ""});
  const auto muscle_id = bag.add_topic({0, "muscle_state", "icosa::msg::MuscleState", "cdr", ""});
  auto map_codec = codec_for("world_map"), state_codec = codec_for("ground_truth"),
       muscle_codec = codec_for("muscle_state");
  const Shape shape = six_bar();
  const int columns = static_cast<int>(std::ceil(std::sqrt(robots)));
  const std::int64_t start_ns = 1'800'000'000'000'000'000;
  msg::WorldMap map;
  map.origin_x_m(-5);
  map.origin_y_m(-5);
  map.spacing_m(1);
  map.columns(41);
  map.rows(41);
  map.heights_m().assign(41 * 41, 0.0f);
  for (int r = 0; r < robots; ++r) {
    msg::RobotStructure structure;
    structure.robot_id(static_cast<std::uint32_t>(r));
    for (int n = 0; n < 12; ++n) structure.rod_ends()[n] = static_cast<std::uint8_t>(n);
    for (int c = 0; c < 24; ++c) {
      structure.cable_ends()[2 * c] = static_cast<std::uint8_t>(shape.cables[c].first);
      structure.cable_ends()[2 * c + 1] = static_cast<std::uint8_t>(shape.cables[c].second);
    }
    structure.rod_radius_m(0.025);
    structure.tension_limit_n(150);
    map.robots().push_back(structure);
  }
  bag.write(map_id, start_ns, map_codec.serialize(&map));
  for (int step = 0; step < 60 * 20; ++step) {
    const double t = step / 20.0;
    const std::int64_t stamp_ns = start_ns + static_cast<std::int64_t>(t * 1e9);
    for (int r = 0; r < robots; ++r) {
      const double cx = 3.0 * (r % columns) + 0.2 * t, cy = 3.0 * (r / columns),
                   angle = 0.3 * t + r;
      msg::GroundTruth state;
      state.robot_id(static_cast<std::uint32_t>(r));
      state.stamp().sec(static_cast<std::int32_t>(t));
      state.stamp().nanosec(static_cast<std::uint32_t>((t - std::floor(t)) * 1e9));
      state.body_pose().position_m().x(cx);
      state.body_pose().position_m().y(cy);
      state.body_pose().position_m().z(0.9);
      state.body_velocity().linear_m_s().x(0.2);
      for (int n = 0; n < 12; ++n) {
        const auto& p = shape.nodes[n];
        const double x = std::cos(angle) * p[0] + std::sin(angle) * p[2];
        const double z = -std::sin(angle) * p[0] + std::cos(angle) * p[2];
        state.rod_end_positions_m()[n].x(cx + x);
        state.rod_end_positions_m()[n].y(cy + p[1]);
        state.rod_end_positions_m()[n].z(0.9 + z);
        state.rod_end_in_contact()[n] = 0.9 + z < 0.2;
      }
      bag.write(state_id, stamp_ns, state_codec.serialize(&state));
      msg::MuscleState muscles;
      muscles.robot_id(static_cast<std::uint32_t>(r));
      for (int c = 0; c < 24; ++c) muscles.tensions_n()[c] = 75 + 70 * std::sin(t + c);
      bag.write(muscle_id, stamp_ns, muscle_codec.serialize(&muscles));
    }
  }
}

// `icosa view --bag` on `port`, stopped (SIGINT) when destroyed.
class ViewProcess {
 public:
  ViewProcess(const std::filesystem::path& bag, unsigned short port) {
    pid_ = ::fork();
    if (pid_ == 0) {
      const std::string port_text = std::to_string(port);
      ::execl(ICOSA_CLI, ICOSA_CLI, "view", "--bag", bag.c_str(), "--port", port_text.c_str(),
              nullptr);
      ::_exit(127);
    }
  }
  ~ViewProcess() {
    ::kill(pid_, SIGINT);
    int status = 0;
    ::waitpid(pid_, &status, 0);
  }

 private:
  pid_t pid_ = -1;
};

double measure_fps(const Options& options, const std::filesystem::path& bag, unsigned short port,
                   int robots) {
  ViewProcess view(bag, port);
  std::this_thread::sleep_for(std::chrono::seconds(1));
  testing::HeadlessChromium browser("http://127.0.0.1:" + std::to_string(port) + "/");
  if (!browser.wait_for(fmt::format("!!window.icosaViewer && icosaViewer.robots >= {}", robots),
                        std::chrono::seconds(60))) {
    throw std::runtime_error("the page never showed the robots");
  }
  std::this_thread::sleep_for(std::chrono::duration<double>(options.settle_s));
  const auto frames = [&] { return browser.evaluate("icosaViewer.frames").get<double>(); };
  const double first = frames();
  const auto start = std::chrono::steady_clock::now();
  std::this_thread::sleep_for(std::chrono::duration<double>(options.measure_s));
  const double last = frames();
  return (last - first) /
         std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

int measure(const Options& options) {
  bench::check_out_folder(options.out);
  std::filesystem::create_directories(options.work_dir);
  const auto many = std::filesystem::path(options.work_dir) / "many.db3";
  const auto one = std::filesystem::path(options.work_dir) / "one.db3";
  write_bag(many, options.robots);
  write_bag(one, 1);
  std::vector<double> many_fps, one_fps;
  const auto port = static_cast<unsigned short>(20000 + ::getpid() % 20000);
  for (int round = 0; round < options.rounds; ++round) {
    one_fps.push_back(measure_fps(options, one, port, 1));
    many_fps.push_back(measure_fps(options, many, port, options.robots));
    fmt::print(stderr, "round {}: 1 robot {:.1f} fps, {} robots {:.1f} fps\n", round + 1,
               one_fps.back(), options.robots, many_fps.back());
  }
  const double ratio = bench::median_of(many_fps) / bench::median_of(one_fps);
  fmt::print(stderr, "median: 1 robot {:.1f} fps, {} robots {:.1f} fps, ratio {:.2f}\n",
             bench::median_of(one_fps), options.robots, bench::median_of(many_fps), ratio);
  if (!options.out.empty()) {
    bench::write_report(
        options.out, "bench_viewer_fps",
        {{"robots", options.robots},
         {"rounds", options.rounds},
         {"settle_s", options.settle_s},
         {"measure_s", options.measure_s},
         {"browser", "headless chromium, SwiftShader WebGL, 1280x720"}},
        {{"one_robot_fps", one_fps}, {"many_robots_fps", many_fps}, {"many_over_one", ratio}});
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  CLI::App app{"Frame rate of the viewer in headless Chromium: N robots against one"};
  app.add_option("--robots", options.robots, "Robots in the big scene")->capture_default_str();
  app.add_option("--rounds", options.rounds, "Alternating rounds (1 robot, then N)")
      ->capture_default_str();
  app.add_option("--measure", options.measure_s, "Seconds of frames counted per round")
      ->capture_default_str();
  app.add_option("--work-dir", options.work_dir, "Where the bags go")->capture_default_str();
  app.add_option("--out", options.out, "Also write the results to this JSON file");
  CLI11_PARSE(app, argc, argv);
  return icosa::bench::run_guarded([&] { return measure(options); });
}
