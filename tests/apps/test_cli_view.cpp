// `icosa view` in a real browser: headless Chromium (SwiftShader WebGL) opens the page while
// the POI mission runs; samples arrive (the page's counters) and the screenshot shows the
// robots' orange where the camera looks. The screenshot is kept as ICOSA_SCREENSHOT (the
// README's picture comes from it).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <thread>

#include "tests/apps/cli_test_support.hpp"
#include "tests/apps/png_image.hpp"
#include "tests/support/headless_chromium.hpp"

namespace icosa::cli_testing {
namespace {

// Orange as the page draws the rods (1.0, 0.55, 0.0) under its lights: red well above green,
// green well above blue.
bool orange(const std::uint8_t* p) {
  return p[0] > 120 && p[0] > 1.4 * p[1] && p[1] > 1.6 * p[2] + 10;
}

unsigned short port_from(const std::string& out) {
  std::smatch match;
  const std::regex url(R"(http://127\.0\.0\.1:(\d+)/)");
  return std::regex_search(out, match, url) ? static_cast<unsigned short>(std::stoi(match[1])) : 0;
}

TEST(CliView, TheBrowserShowsTheRunningMissionsRobots) {
  TemporaryDirectory dir;
  const std::string mission =
      shipped_mission("poi_mission", dir.path(), dir.path() / "summary.json",
                      {{"real_time_factor: 0", "real_time_factor: 1"},
                       {"duration_s: 120", "duration_s: 90"},
                       {"runs/poi_mission/router.json", (dir.path() / "router.json").string()}});
  BackgroundContainer container(mission, 150);
  ASSERT_TRUE(container.wait_until_running(60s)) << container.describe();

  icosa::testing::ChildProcess view({icosa_path(), "view", "--port", "0", "--duration", "140"});
  unsigned short port = 0;
  ASSERT_TRUE(
      icosa::testing::wait_until([&] { return (port = port_from(view.stdout_text())) != 0; }, 20s))
      << view.stdout_text() << view.stderr_text();

  icosa::testing::HeadlessChromium browser("http://127.0.0.1:" + std::to_string(port) + "/");
  ASSERT_TRUE(browser.wait_for(
      "!!window.icosaViewer && icosaViewer.connected && icosaViewer.robots >= 6 && "
      "icosaViewer.samples > 20 && icosaViewer.frames > 5",
      90s))
      << browser.evaluate("JSON.stringify(window.icosaViewer || null)").dump() << "\n"
      << view.stderr_text();
  const int shown = std::stoi(
      browser.evaluate("document.getElementById('sample-count').textContent").get<std::string>());
  EXPECT_GT(shown, 20);
  EXPECT_EQ(browser.evaluate("document.getElementById('connection').textContent"), "connected");
  // The camera frames the robots; let it settle and the cables and plots fill in.
  std::this_thread::sleep_for(4s);
  const std::filesystem::path png = ICOSA_SCREENSHOT;
  browser.screenshot(png);
  const auto image = read_png(png);
  ASSERT_TRUE(image) << png;
  ASSERT_EQ(image->width, 1280);
  ASSERT_EQ(image->height, 720);
  int orange_pixels = 0;
  for (int y = image->height / 5; y < image->height * 4 / 5; ++y) {
    for (int x = image->width / 5; x < image->width * 4 / 5; ++x)
      orange_pixels += orange(image->at(x, y));
  }
  EXPECT_GT(orange_pixels, 300) << "screenshot " << png;
  std::cout << "viewer: " << orange_pixels << " orange pixels in the middle of " << png << "\n";
}

// world_map is keyed by the world: a reader that joins after two worlds started gets both maps.
TEST(CliView, EveryWorldsMapReachesALateReader) {
  TemporaryDirectory dir;
  const auto world = [&](const std::string& name, int robot_id) {
    return write_file(dir.path() / (name + ".yaml"),
                      "clock: wall\ncomponents:\n  - type: world\n    name: " + name +
                          "\n    params: {robot_ids: [" + std::to_string(robot_id) + "]}\n");
  };
  BackgroundContainer first(world("world_a", 0), 60);
  BackgroundContainer second(world("world_b", 1), 60);
  ASSERT_TRUE(first.wait_until_running(30s)) << first.describe();
  ASSERT_TRUE(second.wait_until_running(30s)) << second.describe();
  const auto echo =
      run_icosa({"topic", "echo", "world_map", "--json", "--count", "2", "--timeout", "20"});
  ASSERT_EQ(echo.exit_code, 0) << describe(echo);
  std::set<std::string> worlds;
  std::set<int> robots;
  for (const auto& line : lines_of(echo.out)) {
    const auto map = nlohmann::json::parse(line);
    worlds.insert(map["world"].get<std::string>());
    for (const auto& robot : map["robots"]) robots.insert(robot["robot_id"].get<int>());
  }
  EXPECT_EQ(worlds.size(), 2u) << echo.out.substr(0, 2000);
  EXPECT_EQ(robots, (std::set<int>{0, 1}));
  for (const auto& name : worlds) {
    EXPECT_TRUE(contains(name, "/world_a") || contains(name, "/world_b")) << name;
  }
}

}  // namespace
}  // namespace icosa::cli_testing
