// One rule for the paths in a mission file: relative to the file that names them, and
// $(icosa_config)/ for the shipped config. A mission copied elsewhere, or run from any
// folder, finds its files; a missing one is named with the mission's file, line, component
// and field.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "components/runtime/container.hpp"
#include "components/world/world_component.hpp"
#include "sim/config/config_directory.hpp"
#include "tests/components/container_fixture.hpp"

namespace icosa::testing {
namespace {

namespace fs = std::filesystem;

// A fresh folder (removed at the end) that is the current directory meanwhile, as when a
// user runs a mission from somewhere else.
class ElsewhereFolder {
 public:
  explicit ElsewhereFolder(const std::string& name)
      : root_(fs::temp_directory_path() / (name + "_" + std::to_string(getpid()))),
        previous_(fs::current_path()) {
    fs::create_directories(root_ / "elsewhere");
    fs::current_path(root_ / "elsewhere");
  }
  ~ElsewhereFolder() {
    fs::current_path(previous_);
    fs::remove_all(root_);
  }
  const fs::path& root() const { return root_; }

 private:
  fs::path root_, previous_;
};

components::runtime::ContainerConfig mission_file(const fs::path& file, const std::string& yaml) {
  std::ofstream(file) << yaml;
  components::runtime::ContainerConfig config = components::runtime::load_container_config(file);
  config.participant = components::runtime::apply_environment(config.participant);
  return config;
}

// Configures and starts the mission; true once its world has stepped some sim time.
bool world_runs(const components::runtime::ContainerConfig& config) {
  components::runtime::Container container(config, builtin_registry());
  container.configure();
  container.activate();
  const auto& world =
      static_cast<const components::world::WorldComponent&>(*container.components()[0]);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (world.sim_time_s() < 0.2 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  const bool ran = world.sim_time_s() >= 0.2;
  container.shutdown();
  return ran;
}

constexpr const char* kWorld = R"(clock: wall
components:
  - type: world
    name: arena
    params: {world_file: WORLD, real_time_factor: 0, duration_s: 0.5}
)";

std::string with_world(const std::string& world) {
  std::string yaml = kWorld;
  return yaml.replace(yaml.find("WORLD"), 5, world);
}

TEST(MissionFilePaths, ACopiedMissionFindsTheWorldFileBesideIt) {
  const ElsewhereFolder folder("icosa_copied_mission");
  fs::create_directories(folder.root() / "mission");
  fs::copy_file(sim::config::config_directory() / "worlds/roll_openloop.yaml",
                folder.root() / "mission/field.yaml");
  EXPECT_TRUE(
      world_runs(mission_file(folder.root() / "mission/run.yaml", with_world("field.yaml"))));
}

TEST(MissionFilePaths, TheShippedConfigIsFoundFromAnyFolder) {
  const ElsewhereFolder folder("icosa_shipped_config");
  // Named relative to the current directory, as `icosa run ../run.yaml` does.
  std::string yaml = with_world("$(icosa_config)/worlds/roll_openloop.yaml") +
                     "  - type: openloop_locomotion\n"
                     "    params: {policy_file: $(icosa_config)/policies/openloop_roll.yaml}\n";
  EXPECT_TRUE(world_runs(mission_file("../run.yaml", yaml)));
}

TEST(MissionFilePaths, AMissingWorldFileNamesMissionLineComponentAndField) {
  const ElsewhereFolder folder("icosa_missing_world");
  const fs::path mission = folder.root() / "run.yaml";
  components::runtime::Container container(mission_file(mission, with_world("worlds/field.yaml")),
                                           builtin_registry());
  try {
    container.configure();
    ADD_FAILURE() << "a mission without its world file was accepted";
  } catch (const sim::config::ConfigError& error) {
    const std::string what = error.what();
    EXPECT_NE(what.find(mission.string() + ":5:"), std::string::npos) << what;
    EXPECT_NE(what.find("component 'arena'"), std::string::npos) << what;
    EXPECT_NE(what.find("components[0].params.world_file"), std::string::npos) << what;
    EXPECT_NE(what.find((folder.root() / "worlds/field.yaml").string()), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace icosa::testing
