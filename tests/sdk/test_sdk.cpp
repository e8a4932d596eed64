// The installed SDK as a user meets it (the fixture sdk_install_and_build_projects installed
// this build into a temporary prefix and built tests/sdk's two projects against it): the
// installed icosa finds its presets through the prefix, hosts an out-of-tree plugin beside
// built-in components, refuses broken plugins with one line, and talks to a plain Fast DDS
// program that knows icosa only from the installed IDL and the documented QoS.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "tests/apps/cli_test_support.hpp"

namespace {

using namespace icosa::cli_testing;
namespace fs = std::filesystem;

const fs::path kPrefix = ICOSA_SDK_PREFIX;
const fs::path kProjects = ICOSA_SDK_PROJECTS;
const fs::path kPlugin = kProjects / "plugin" / "libspeed_watcher.so";
const fs::path kDuplicatePlugin = kProjects / "plugin" / "libduplicate_type.so";
const fs::path kForeignRobot = kProjects / "foreign" / "foreign_robot";
const fs::path kPlainForeignRobot = kProjects / "foreign_plain" / "foreign_robot";

std::string domain_id() { return std::to_string(ICOSA_TEST_DOMAIN_ID); }

// `icosa topic echo ground_truth --robot ID` prints `count` samples, all of robot ID.
void expect_echo_shows_only_robot(int robot_id, int count) {
  const auto echo =
      run_icosa({"topic", "echo", "ground_truth", "--robot", std::to_string(robot_id), "--json",
                 "--count", std::to_string(count), "--timeout", "10", "--domain", domain_id()});
  ASSERT_EQ(echo.exit_code, 0) << describe(echo);
  for (const auto& line : lines_of(echo.out)) {
    EXPECT_EQ(nlohmann::json::parse(line)["robot_id"], robot_id) << line;
  }
}

TEST(Sdk, InstallsTheLayoutTheDocsDescribe) {
  for (const fs::path& part :
       {fs::path("bin/icosa"), fs::path("include/icosa/components/runtime/component.hpp"),
        fs::path("include/icosa/components/runtime/plugin.hpp"),
        fs::path("include/icosa/msg/ground_truth.h"), fs::path("share/icosa/idl/ground_truth.idl"),
        fs::path("share/icosa/config/robots/superball.yaml"),
        fs::path("share/icosa/config/missions/poi_mission.yaml"),
        fs::path("share/icosa/viewer/index.html"),
        fs::path("share/icosa/viewer/node_modules/three/build/three.module.js")}) {
    EXPECT_TRUE(fs::exists(kPrefix / part)) << part;
  }
  EXPECT_TRUE(fs::exists(fs::path(ICOSA_SDK_LIBDIR) / "cmake/icosa/icosaConfig.cmake"));
  EXPECT_TRUE(fs::exists(fs::path(ICOSA_SDK_LIBDIR) / "libicosa_components_runtime.so"));
  EXPECT_TRUE(fs::exists(kPlugin)) << "the fixture did not build the plugin project";
}

// The component interface carries no Fast DDS type: compiling the plugin (which includes
// component.hpp and plugin.hpp) read no DDS entity or QoS header. Generated messages still
// use Fast DDS's bounded string utility (fastrtps/utils/fixed_size_string.hpp).
TEST(Sdk, TheComponentInterfaceIncludesNoFastDdsApi) {
  const std::string depends = icosa::testing::read_text(
      kProjects / "plugin/CMakeFiles/speed_watcher.dir/speed_watcher.cpp.o.d");
  ASSERT_FALSE(depends.empty()) << "no dependency file of the plugin's compilation";
  EXPECT_TRUE(contains(depends, "components/runtime/component.hpp")) << depends;
  for (const char* api : {"/fastdds/dds/", "/fastdds/rtps/", "/fastrtps/types/"}) {
    EXPECT_FALSE(contains(depends, api)) << "the plugin's compilation includes " << api;
  }
}

// Presets come from the prefix the libraries sit in, not from the source tree: a moved copy
// of the prefix reads its own share/icosa/config.
TEST(Sdk, InstalledProgramsFindPresetsThroughTheirPrefix) {
  TemporaryDirectory moved;
  fs::copy(kPrefix, moved.path() / "p", fs::copy_options::recursive);
  const std::string icosa = (moved.path() / "p/bin/icosa").string();
  const auto out = moved.path() / "out";
  auto ok =
      icosa::testing::run_command({"/usr/bin/env", "-u", "ICOSA_CONFIG_DIR", icosa, "sim",
                                   "--model", "superball", "--time", "0.05", "--out", out.string()},
                                  60s);
  EXPECT_EQ(ok.exit_code, 0) << describe(ok);
  // The viewer's page and three.js too (share/icosa/viewer).
  auto view = icosa::testing::run_command(
      {icosa, "view", "--port", "0", "--duration", "1", "--domain", domain_id()}, 30s);
  EXPECT_EQ(view.exit_code, 0) << describe(view);
  EXPECT_TRUE(contains(view.out, "view: http://127.0.0.1:")) << view.out;

  fs::remove(moved.path() / "p/share/icosa/config/robots/superball.yaml");
  auto missing =
      icosa::testing::run_command({"/usr/bin/env", "-u", "ICOSA_CONFIG_DIR", icosa, "sim",
                                   "--model", "superball", "--time", "0.05", "--out", out.string()},
                                  60s);
  expect_user_error(missing, {"superball", (moved.path() / "p/share/icosa/config").string()});
}

TEST(Sdk, ComponentsListsAPluginsTypes) {
  const auto listed = run_icosa({"components", "--plugin", kPlugin.string()});
  ASSERT_EQ(listed.exit_code, 0) << describe(listed);
  bool plugin_type = false;
  bool builtin_type = false;
  for (const auto& line : lines_of(listed.out)) {
    if (line.rfind("speed_watcher", 0) == 0) {
      plugin_type = true;
      EXPECT_TRUE(contains(line, "[plugin " + kPlugin.string() + "]")) << line;
    }
    if (line.rfind("demo_robot", 0) == 0) builtin_type = true;
  }
  EXPECT_TRUE(plugin_type) << listed.out;
  EXPECT_TRUE(builtin_type) << listed.out;
  // Without the plugin the type is unknown.
  EXPECT_FALSE(contains(run_icosa({"components"}).out, "speed_watcher"));
}

TEST(Sdk, BrokenPluginsAreOneLineErrors) {
  expect_user_error(run_icosa({"components", "--plugin", "/nonexistent/libnothing.so"}),
                    {"/nonexistent/libnothing.so", "no such file"});
  // A shared library that is not a plugin.
  const std::string not_plugin = (fs::path(ICOSA_SDK_LIBDIR) / "libicosa_sim_config.so").string();
  expect_user_error(run_icosa({"components", "--plugin", not_plugin}),
                    {not_plugin, "icosa_register_components"});
  expect_user_error(run_icosa({"components", "--plugin", kDuplicatePlugin.string()}),
                    {"demo_robot", kDuplicatePlugin.string(), "already registered by built-in"});
  expect_user_error(
      run_icosa({"components", "--plugin", kPlugin.string(), "--plugin", kPlugin.string()}),
      {"speed_watcher", "already registered by plugin"});

  TemporaryDirectory dir;
  const auto file = write_file(dir.path() / "c.yaml",
                               "plugins: [./libmissing.so]\n"
                               "components:\n  - type: demo_robot\n");
  expect_user_error(run_icosa({"run", file, "--duration", "1"}),
                    {"c.yaml:1", "plugins[0]", "libmissing.so", "no such file"});
}

// The plugin's component runs beside built-in ones in one `icosa run`, and its warning
// reaches another process on component_status.
TEST(Sdk, RunHostsAPluginBesideBuiltInComponents) {
  TemporaryDirectory dir;
  fs::copy(kPlugin, dir.path() / "libspeed_watcher.so");
  const auto file =
      write_file(dir.path() / "watch.yaml", "domain_id: " + domain_id() +
                                                "\n"
                                                "plugins: [./libspeed_watcher.so]\n"
                                                "components:\n"
                                                "  - type: demo_robot\n"
                                                "    name: robots\n"
                                                "    params: {robot_ids: [3], speed_m_s: 0.4}\n"
                                                "  - type: state_estimator\n"
                                                "    params: {robot_ids: [3], source: "
                                                "ground_truth}\n"
                                                "  - type: speed_watcher\n"
                                                "    name: watcher\n"
                                                "    params: {max_speed_m_s: 0.25, repeat_s: 1}\n");
  BackgroundContainer container(file);
  ASSERT_TRUE(container.wait_until_running()) << container.describe();
  EXPECT_TRUE(contains(container.stdout_text(), "watcher (speed_watcher): active"))
      << container.describe();

  bool warned = false;
  for (int attempt = 0; attempt < 10 && !warned; ++attempt) {
    const auto nodes =
        run_icosa({"node", "list", "--json", "--wait", "1", "--domain", domain_id()});
    ASSERT_EQ(nodes.exit_code, 0) << describe(nodes);
    for (const auto& component : nlohmann::json::parse(nodes.out)) {
      if (component["component"] == "watcher" && component["level"] == "warning") {
        EXPECT_TRUE(contains(component["message"], "robot 3 is too fast")) << component.dump();
        warned = true;
      }
    }
  }
  EXPECT_TRUE(warned) << container.describe();

  // The same warning, as a line on the topic `log` (repeated every second while it lasts).
  const auto log = run_icosa({"log", "--level", "warning", "--component", "watcher", "--json",
                              "--count", "1", "--timeout", "10", "--domain", domain_id()});
  ASSERT_EQ(log.exit_code, 0) << describe(log);
  const auto line = nlohmann::json::parse(lines_of(log.out).at(0));
  EXPECT_EQ(line["level"], "warning");
  EXPECT_EQ(line["component"], "watcher");
  EXPECT_TRUE(contains(line["text"], "robot 3 is too fast")) << line.dump();
  EXPECT_EQ(container.stop(SIGINT), 0) << container.describe();
}

// A plain Fast DDS program (its own generated types, its own QoS) exchanges samples with
// icosa components: they get its ground_truth, it gets their muscle_command.
TEST(Sdk, ForeignFastDdsProgramExchangesSamplesWithComponents) {
  TemporaryDirectory dir;
  const auto summary = dir.path() / "flow.json";
  const auto file =
      write_file(dir.path() / "fleet.yaml", "domain_id: " + domain_id() +
                                                "\n"
                                                "components:\n"
                                                "  - type: demo_commander\n"
                                                "    params: {robot_ids: [7], rate_hz: 10}\n"
                                                "  - type: flow_monitor\n"
                                                "    params: {report_period_s: 0, summary_file: " +
                                                summary.string() + "}\n");
  BackgroundContainer container(file);
  ASSERT_TRUE(container.wait_until_running()) << container.describe();

  icosa::testing::ChildProcess robot({kForeignRobot.string(), domain_id(), "7", "6"});
  // icosa's content filter on robot_id works on the foreign writer.
  ASSERT_NO_FATAL_FAILURE(expect_echo_shows_only_robot(7, 3));
  EXPECT_EQ(robot.wait(20s), 0) << "robot stdout:\n"
                                << robot.stdout_text() << "robot stderr:\n"
                                << robot.stderr_text();
  EXPECT_TRUE(contains(robot.stdout_text(), "muscle_command for robot 7")) << robot.stdout_text();
  EXPECT_FALSE(contains(robot.stderr_text(), "No TypeObject")) << robot.stderr_text();

  ASSERT_EQ(container.stop(SIGINT), 0) << container.describe();
  std::ifstream in(summary);
  ASSERT_TRUE(in.good()) << container.describe();
  const auto flows = nlohmann::json::parse(in);
  EXPECT_GT(flows["topics"]["ground_truth"]["per_robot"]["7"].get<int>(), 10) << flows.dump();
}

// Without -typeobject too, icosa's robot filter works on a foreign writer: with its type
// information kept out of discovery (the contract), the reader filters, nothing is logged.
TEST(Sdk, RobotFilterWorksOnWritersWithoutTypeObjects) {
  icosa::testing::ChildProcess seven({kPlainForeignRobot.string(), domain_id(), "7", "5"});
  icosa::testing::ChildProcess eight({kPlainForeignRobot.string(), domain_id(), "8", "5"});
  ASSERT_NO_FATAL_FAILURE(expect_echo_shows_only_robot(8, 10));
  seven.wait(15s);
  eight.wait(15s);
  EXPECT_FALSE(contains(eight.stderr_text(), "No TypeObject")) << eight.stderr_text();
}

}  // namespace
